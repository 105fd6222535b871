/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "angleDefect.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

// Eq. 3.7's full angle; pi for a boundary point (geodesic boundary)
Foam::scalar fullAngle(const bool onBoundary)
{
    using Foam::constant::mathematical::pi;
    return onBoundary ? pi : 2*pi;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::curvatureKernels::restrictAngleSums
(
    const surfaceTopology& topology,
    scalarField& angleSum
)
{
    // A point's defect is 2 pi - angleSum: adding w_i (theta_c - 2 pi) to
    // its angle sum adds w_i (2 pi - theta_c) to its defect
    for (label v = 0; v < topology.nVirtualPoints(); ++v)
    {
        angleSum[topology.nPoints() + v] -= fullAngle(false);
    }
    topology.restrictSums(angleSum);
}


Foam::scalar Foam::curvatureKernels::gaussCurvature
(
    const scalar angleSum,
    const scalar area,
    const bool onBoundary
)
{
    // Eq. 3.7
    return (fullAngle(onBoundary) - angleSum)/area;
}


void Foam::curvatureKernels::gaussCurvatureAdjoint
(
    const scalar gaussCurvature,
    const scalar area,
    const scalar dCdK,
    scalar& dCdAngleSum,
    scalar& dCdArea
)
{
    dCdAngleSum = -dCdK/area;
    dCdArea = -dCdK*gaussCurvature/area;
}

// ************************************************************************* //
