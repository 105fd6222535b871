/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

Class
    Foam::surfaceGeometry

Description
    The per-face geometry of one evaluation, computed once from the points
    and read by every step that needs it (polygon fan weights, feature
    edges, eq. 6.1, the reverse sweep), as geometry-central derives its
    quantities once from the positions:
    \vartable
        S_f    | face area vector (face::areaNormal: its centre
               | triangulation, equal to 1/2 sum_k x_k x x_k+1)
        |S_f|  | face area, zero where it is not finite
        n_f    | S_f/|S_f| (unitVector), zero for a zero-area face
        shape  | obtuse, stretched and collapsed bits (faceShape::of)
    \endvartable
    Unit normals are not stored: they are one division from S_f.

    areaVectorAdjoint() is the one face-area Jacobian of the library:
    dS_f/dx_k = 1/2 (x_k+1 - x_k-1) x (.), exact for the area vector of
    any polygon, so the reverse sweep of eq. 6.1 and of the polygons' fan
    weights both use it.

SourceFiles
    surfaceGeometry.C

\*---------------------------------------------------------------------------*/

#ifndef surfaceGeometry_H
#define surfaceGeometry_H

#include "faceList.H"
#include "pointField.H"
#include "scalarField.H"
#include "unitVector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class surfaceGeometry Declaration
\*---------------------------------------------------------------------------*/

class surfaceGeometry
{
    // Private Data

        //- S_f of each face
        vectorField areaVectors_;

        //- |S_f| of each face, zero where not finite
        scalarField areas_;

        //- Obtuse, stretched and collapsed bits of each face
        //  (faceShape::of)
        List<unsigned char> shapes_;


public:

    // Constructors

        //- Empty: no faces
        surfaceGeometry() = default;

        //- The geometry of these faces at these points
        surfaceGeometry(const UList<face>& faces, const pointField& points);


    // Member Functions

        //- The geometry at moved points, in the storage of the last (an
        //  evaluation of a moving mesh allocates nothing here)
        void update(const UList<face>& faces, const pointField& points);

        label size() const { return areas_.size(); }

        const vectorField& areaVectors() const { return areaVectors_; }

        const scalarField& areas() const { return areas_; }

        //- The faces' obtuse and stretched bits
        const UList<unsigned char>& shapes() const { return shapes_; }

        //- n_f, zero for a zero-area face
        vector unitNormal(const label facei) const
        {
            return unitVector::of(areaVectors_[facei]);
        }

        //- Add (dS_f/dx)^T dCdS to dCdx of the face's points
        static void areaVectorAdjoint
        (
            const face& f,
            const pointField& points,
            const vector& dCdS,
            vectorField& dCdx
        );

        //- Add (d|S_f|/dx)^T dC/d|S_f| of every face to dCdx (faces whose
        //  area is not > 0 or has no adjoint add nothing)
        void addAreaGradient
        (
            const UList<face>& faces,
            const pointField& points,
            const scalarUList& dCdAreas,
            vectorField& dCdx
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
