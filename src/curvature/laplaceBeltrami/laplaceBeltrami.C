/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "laplaceBeltrami.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::curvatureKernels::accumulateLaplacian
(
    const surfaceTopology& topology,
    const pointField& points,
    const triangleGeometry& geometry,
    vectorField& laplacian
)
{
    const triFaceList& triangles = topology.triangles();
    const scalarList& weights = geometry.weights();
    const List<triangleShape>& shapes = geometry.shapes();
    const boolList& valid = geometry.valid();

    laplacian.setSize(topology.nExtendedPoints());
    laplacian = Zero;

    forAll(triangles, trii)
    {
        if (!valid[trii])
        {
            continue;
        }
        const triFace& tri = triangles[trii];
        const triangleShape& shape = shapes[trii];
        const scalar w = weights[trii];

        for (label i = 0; i < 3; ++i)
        {
            const label j = (i + 1) % 3;
            const label k = (i + 2) % 3;
            const point& ri = points[tri[i]];

            // Eq. 2.35: edge ij lies opposite vertex k, edge ik opposite j
            laplacian[tri[i]] +=
                0.5*w
               *(
                    shape.cot[k]*(points[tri[j]] - ri)
                  + shape.cot[j]*(points[tri[k]] - ri)
                );
        }
    }
}

// ************************************************************************* //
