/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "laplaceBeltrami.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::curvatureKernels::meanCurvatureAdjoint
(
    const vector& laplacian,
    const vector& unitNormal,
    const scalar area,
    const scalar dCdH,
    vector& dCdLaplacian,
    vector& dCdUnitNormal,
    scalar& dCdArea
)
{
    const scalar scale = dCdH/(2*area);
    dCdLaplacian = scale*unitNormal;
    dCdUnitNormal = scale*laplacian;
    dCdArea = -dCdH*meanCurvature(laplacian, unitNormal, area)/area;
}

// ************************************************************************* //
