/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "faceInterpolation.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::curvatureKernels::pointToFace
(
    const UList<face>& faces,
    const scalarUList& pointValues,
    const labelUList& pointFlags,
    const label excludedMask,
    scalarField& faceValues,
    boolList& faceIncluded
)
{
    faceValues.setSize(faces.size());
    faceIncluded.setSize(faces.size());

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
        faceValues[facei] = n ? sum/n : 0;
        faceIncluded[facei] = (n > 0);
    }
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
