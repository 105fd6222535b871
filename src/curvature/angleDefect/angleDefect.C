/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "angleDefect.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::curvatureKernels::accumulateAngles
(
    const surfaceTopology& topology,
    const triangleGeometry& geometry,
    scalarField& angleSum
)
{
    const triFaceList& triangles = topology.triangles();
    const scalarList& weights = topology.triangleWeights();
    const List<triangleShape>& shapes = geometry.shapes();
    const boolList& valid = geometry.valid();

    angleSum.setSize(topology.nPoints());
    angleSum = Zero;

    forAll(triangles, trii)
    {
        if (!valid[trii])
        {
            continue;
        }
        const triFace& tri = triangles[trii];
        for (label i = 0; i < 3; ++i)
        {
            angleSum[tri[i]] += weights[trii]*shapes[trii].angle[i];
        }
    }
}


Foam::scalar Foam::curvatureKernels::gaussCurvature
(
    const scalar angleSum,
    const scalar area,
    const bool onBoundary
)
{
    using constant::mathematical::pi;

    // Eq. 3.7; pi for a boundary point (geodesic boundary)
    const scalar fullAngle = onBoundary ? pi : 2*pi;
    return (fullAngle - angleSum)/area;
}

// ************************************************************************* //
