/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "surfaceGeometry.H"
#include "faceShape.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::surfaceGeometry::surfaceGeometry
(
    const UList<face>& faces,
    const pointField& points
)
{
    update(faces, points);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::surfaceGeometry::update
(
    const UList<face>& faces,
    const pointField& points
)
{
    areaVectors_.setSize(faces.size());
    areas_.setSize(faces.size());
    shapes_.setSize(faces.size());
    forAll(faces, facei)
    {
        areaVectors_[facei] = faces[facei].areaNormal(points);
        const scalar area = mag(areaVectors_[facei]);
        areas_[facei] = std::isfinite(area) ? area : 0;
        // Here, while the face's points are in cache
        shapes_[facei] = faceShape::of(faces[facei], points);
    }
}


void Foam::surfaceGeometry::areaVectorAdjoint
(
    const face& f,
    const pointField& points,
    const vector& dCdS,
    vectorField& dCdx
)
{
    forAll(f, k)
    {
        dCdx[f[k]] +=
            0.5*((points[f.nextLabel(k)] - points[f.prevLabel(k)]) ^ dCdS);
    }
}


void Foam::surfaceGeometry::addAreaGradient
(
    const UList<face>& faces,
    const pointField& points,
    const scalarUList& dCdAreas,
    vectorField& dCdx
) const
{
    forAll(faces, facei)
    {
        const scalar area = areas_[facei];
        if (!(area > 0) || dCdAreas[facei] == 0)
        {
            continue;
        }
        // d|S|/dS = S/|S|
        areaVectorAdjoint
        (
            faces[facei], points, dCdAreas[facei]*areaVectors_[facei]/area,
            dCdx
        );
    }
}

// ************************************************************************* //
