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


template<int N>
void Foam::curvatureKernels::pointToFace
(
    const UList<face>& faces,
    const FixedList<const scalarUList*, N>& pointValues,
    const boolUList& pointUsable,
    const FixedList<scalarField*, N>& faceValues
)
{
    for (scalarField* values : faceValues)
    {
        values->setSize(faces.size());
    }
    forAll(faces, facei)
    {
        scalar sum[N];
        for (int i = 0; i < N; ++i)
        {
            sum[i] = 0;
        }
        label n = 0;
        for (const label pointi : faces[facei])
        {
            if (pointUsable[pointi])
            {
                for (int i = 0; i < N; ++i)
                {
                    sum[i] += (*pointValues[i])[pointi];
                }
                ++n;
            }
        }
        for (int i = 0; i < N; ++i)
        {
            (*faceValues[i])[facei] = n ? sum[i]/n : scalar(0);
        }
    }
}


template void Foam::curvatureKernels::pointToFace<1>
(
    const UList<face>&,
    const FixedList<const scalarUList*, 1>&,
    const boolUList&,
    const FixedList<scalarField*, 1>&
);
template void Foam::curvatureKernels::pointToFace<4>
(
    const UList<face>&,
    const FixedList<const scalarUList*, 4>&,
    const boolUList&,
    const FixedList<scalarField*, 4>&
);


Foam::tmp<Foam::scalarField> Foam::curvatureKernels::pointToFace
(
    const UList<face>& faces,
    const scalarUList& pointValues,
    const boolUList& pointUsable
)
{
    auto tfaceValues = tmp<scalarField>::New();
    pointToFace<1>
    (
        faces, {&pointValues}, pointUsable, {&tfaceValues.ref()}
    );
    return tfaceValues;
}


void Foam::curvatureKernels::areaNormalise
(
    const scalarUList& faceValues,
    const scalarUList& faceAreas,
    const scalar totalArea,
    scalarField& normalised
)
{
    normalised.setSize(faceValues.size());
    if (!(totalArea > 0))
    {
        normalised = Zero;
        return;
    }
    // Eq. 6.1
    forAll(normalised, facei)
    {
        normalised[facei] = faceValues[facei]*faceAreas[facei]/totalArea;
    }
}


Foam::tmp<Foam::scalarField> Foam::curvatureKernels::areaNormalise
(
    const scalarUList& faceValues,
    const scalarUList& faceAreas,
    const scalar totalArea
)
{
    auto tnormalised = tmp<scalarField>::New();
    areaNormalise(faceValues, faceAreas, totalArea, tnormalised.ref());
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


Foam::scalar Foam::curvatureKernels::areaNormaliseAdjoint
(
    const scalarUList& dCdNormalised,
    const scalarUList& faceValues,
    const scalarUList& faceAreas,
    const scalar totalArea,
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
        return 0;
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
    return throughTotal;
}


// ************************************************************************* //
