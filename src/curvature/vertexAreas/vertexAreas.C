/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "vertexAreas.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::curvatureKernels::accumulateVertexAreas
(
    const surfaceTopology& topology,
    const triangleGeometry& geometry,
    const UList<vertexShares>& triangleShares,
    scalarField& area,
    vectorField& normal
)
{
    const triFaceList& triangles = topology.triangles();
    const scalarList& weights = geometry.weights();
    const List<triangleShape>& shapes = geometry.shapes();
    const vectorField& areaVectors = geometry.areaVectors();
    const boolList& valid = geometry.valid();

    area.setSize(topology.nExtendedPoints());
    normal.setSize(topology.nExtendedPoints());
    area = Zero;
    normal = Zero;

    forAll(triangles, trii)
    {
        if (!valid[trii])
        {
            continue;
        }
        const triFace& tri = triangles[trii];
        const vertexShares& share = triangleShares[trii];

        for (label i = 0; i < 3; ++i)
        {
            const scalar part = weights[trii]*share[i];

            // Eq. 2.11
            area[tri[i]] += part*shapes[trii].area;
            // Eqs. 2.13, 2.16
            normal[tri[i]] += part*areaVectors[trii];
        }
    }
}

// ************************************************************************* //
