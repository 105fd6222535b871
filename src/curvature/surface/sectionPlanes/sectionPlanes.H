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
    Foam::sectionPlanes

Description
    The planes through the points at a completed edge of a surface (the
    symmetry, empty and wedge planes that edgeCompletion finds on the mesh),
    the rotations of wedge points and the wedge axis, as arrays: the pure
    geometry that turns the node normal of the faces into the normal of the
    section curve (curvatureKernels::sectionCurvature).  It knows no mesh
    and does no communication, so the kernels may use it.

    The normal of a point lies in every plane through it and is normal to
    the section's tangent (sectionNormal()).  The faces of a wedge lie
    between its planes, so their normals lie in its centre plane: at a point
    of a wedge plane they are rotated by the half wedge angle into that
    plane (projecting them would shorten their radial part by the cosine of
    that angle).

SourceFiles
    sectionPlanes.C

\*---------------------------------------------------------------------------*/

#ifndef sectionPlanes_H
#define sectionPlanes_H

#include "labelList.H"
#include "point.H"
#include "vectorList.H"
#include "tensorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class sectionPlanes Declaration
\*---------------------------------------------------------------------------*/

class sectionPlanes
{
    // Private Data

        //- curvatureFlags bits symmetry, section2D, axisymmetric of each
        //  point (empty where there is none anywhere)
        labelList kinds_;

        //- Unit normals of the planes each point's normal lies in
        List<vectorList> planes_;

        //- Rotation from the wedge's centre plane to the point's wedge
        //  plane (wedgePolyPatch::faceT), where there are wedge points
        tensorField rotations_;

        //- The axis of the wedge patches: unit direction (or zero) and a
        //  point
        vector axis_;
        point axisPoint_;


    // Private Member Functions

        //- An orthonormal basis of the span of the point's plane normals
        label sectionBasis(const label pointi, vectorList& basis) const;


public:

    // Constructors

        //- None: a surface without such planes
        sectionPlanes();

        //- From each point's kind (curvatureFlags bits) and plane normals,
        //  the rotations of wedge points (or none) and the wedge axis (a
        //  unit direction, or zero for none), which it takes over
        sectionPlanes
        (
            labelList&& kinds,
            List<vectorList>&& planes,
            tensorField&& rotations,
            const vector& axis,
            const point& axisPoint
        );


    // Member Functions

        //- The curvatureFlags bits of a point (symmetry, section2D,
        //  axisymmetric)
        label kind(const label pointi) const
        {
            return kinds_.empty() ? 0 : kinds_[pointi];
        }

        //- The section curve's normal direction at a point from the node
        //  normal v of the faces and the section tangent t
        //  (curvatureKernels::accumulateSection): v rotated into the
        //  point's wedge plane (wedge points), without its components
        //  normal to the point's planes and, where there is one plane only
        //  (elsewhere the planes fix it), along t.  Linear in v.
        vector sectionNormal
        (
            const label pointi,
            const vector& v,
            const vector& t
        ) const;

        //- The adjoint of sectionNormal: dC/dv and dC/dt from dC/dn
        void sectionNormalAdjoint
        (
            const label pointi,
            const vector& v,
            const vector& t,
            const vector& dCdNormal,
            vector& dCdv,
            vector& dCdt
        ) const;

        //- The wedge axis: unit direction (zero: none) and a point of it
        const vector& axis() const { return axis_; }
        const point& axisPoint() const { return axisPoint_; }

        //- Distance of p from the wedge axis, and the unit vector from the
        //  axis to p (zero on the axis)
        scalar radial(const point& p, vector& unitRadial) const;

        //- The adjoint of radial: dC/dp from dC/dr and dC/d(unit radial)
        vector radialAdjoint
        (
            const point& p,
            const scalar dCdr,
            const vector& dCdUnitRadial
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
