/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "vertexAreas.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::vector Foam::curvatureKernels::unitNormalAdjoint
(
    const vector& normalSum,
    const vector& dCdUnitNormal,
    const scalar orientation
)
{
    // dn/dN = s (I - N N^T/|N|^2)/|N|, symmetric
    const scalar normalMag = mag(normalSum);
    const vector direction = normalSum/normalMag;
    return
        orientation
       *(dCdUnitNormal - (dCdUnitNormal & direction)*direction)/normalMag;
}

// ************************************************************************* //
