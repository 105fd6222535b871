/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "faceInterpolation.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::boolList Foam::curvatureKernels::includedFaces
(
    const UList<face>& faces,
    const labelUList& pointFlags,
    const label excludedMask
)
{
    boolList included(faces.size(), false);
    forAll(faces, facei)
    {
        for (const label pointi : faces[facei])
        {
            if (!(pointFlags[pointi] & excludedMask))
            {
                included[facei] = true;
                break;
            }
        }
    }
    return included;
}


Foam::tmp<Foam::scalarField> Foam::curvatureKernels::pointToFace
(
    const UList<face>& faces,
    const scalarUList& pointValues,
    const labelUList& pointFlags,
    const label excludedMask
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
            if (!(pointFlags[pointi] & excludedMask))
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
        tnormalised.ref() = scalarField(faceValues)*faceAreas/totalArea;
    }
    return tnormalised;
}

// ************************************************************************* //
