/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "faceInterpolation.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::curvatureKernels::includedFaces
(
    const UList<face>& faces,
    const boolUList& pointUsable,
    const labelUList& pointFlags,
    boolList& included,
    labelList& faceFlags
)
{
    included.setSize(faces.size());
    faceFlags.setSize(faces.size());
    forAll(faces, facei)
    {
        bool anyUsable = false;
        label flags = 0;
        for (const label pointi : faces[facei])
        {
            anyUsable = anyUsable || pointUsable[pointi];
            flags |= pointFlags[pointi];
        }
        included[facei] = anyUsable;
        faceFlags[facei] = flags;
    }
}


Foam::tmp<Foam::scalarField> Foam::curvatureKernels::pointToFace
(
    const UList<face>& faces,
    const scalarUList& pointValues,
    const boolUList& pointUsable
)
{
    auto tfaceValues = tmp<scalarField>::New(faces.size(), Zero);
    scalarField& faceValues = tfaceValues.ref();

    forAll(faces, facei)
    {
        scalar sum = 0;
        label n = 0;
        for (const label pointi : faces[facei])
        {
            if (pointUsable[pointi])
            {
                sum += pointValues[pointi];
                ++n;
            }
        }
        if (n)
        {
            faceValues[facei] = sum/n;
        }
    }
    return tfaceValues;
}


Foam::tmp<Foam::scalarField> Foam::curvatureKernels::areaNormalise
(
    const scalarUList& faceValues,
    const scalarUList& faceAreas,
    const scalar totalArea
)
{
    auto tnormalised = tmp<scalarField>::New(faceValues.size(), Zero);
    if (totalArea > 0)
    {
        // Eq. 6.1
        scalarField& normalised = tnormalised.ref();
        forAll(normalised, facei)
        {
            normalised[facei] = faceValues[facei]*faceAreas[facei]/totalArea;
        }
    }
    return tnormalised;
}



void Foam::curvatureKernels::pointToFaceAdjoint
(
    const UList<face>& faces,
    const scalarUList& dCdFace,
    const boolUList& pointUsable,
    scalarField& dCdPoint
)
{
    forAll(faces, facei)
    {
        label n = 0;
        for (const label pointi : faces[facei])
        {
            n += pointUsable[pointi];
        }
        for (const label pointi : faces[facei])
        {
            if (pointUsable[pointi])
            {
                dCdPoint[pointi] += dCdFace[facei]/n;
            }
        }
    }
}


void Foam::curvatureKernels::areaNormaliseAdjoint
(
    const scalarUList& dCdNormalised,
    const scalarUList& faceValues,
    const scalarUList& faceAreas,
    const scalar totalArea,
    const pointSynchroniser& synchroniser,
    scalarField& dCdFaceValues,
    scalarField& dCdFaceAreas
)
{
    dCdFaceValues.setSize(faceValues.size());
    dCdFaceAreas.setSize(faceValues.size());
    dCdFaceValues = Zero;
    dCdFaceAreas = Zero;
    if (!(totalArea > 0))
    {
        return;
    }

    // d/dS_g of kappa_f S_f/sum(S): kappa_f/sum(S) for g = f, and
    // - kappa_f S_f/sum(S)^2 for every g
    scalar throughTotal = 0;
    forAll(faceValues, facei)
    {
        dCdFaceValues[facei] = dCdNormalised[facei]*faceAreas[facei]/totalArea;
        dCdFaceAreas[facei] = dCdNormalised[facei]*faceValues[facei]/totalArea;
        throughTotal -=
            dCdNormalised[facei]*faceValues[facei]*faceAreas[facei]
           /sqr(totalArea);
    }
    scalarList total(1, throughTotal);
    synchroniser.sumReduce(total);
    dCdFaceAreas += total[0];
}


// ************************************************************************* //
