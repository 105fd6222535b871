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
    Foam::curvatureEstimators::blended

Description
    Per point, the blend of the jet fits (fitted) and the cotangent
    estimator (cotangent, area scheme voronoi by default) by a smooth
    weight w in [0, 1]:
    \verbatim
        H = w H_fit + (1 - w) H_cot,    K = w K_fit + (1 - w) K_cot
    \endverbatim
    The cotangent estimate is the better one where its errors cancel: on
    a structured grid (its one-ring the smooth image of a regular lattice)
    and wherever the surface is umbilic (a sphere: it is nearly exact on
    any inscribed mesh).  Its error does not vanish with the spacing on an
    irregular ring where the principal curvatures differ; there the fit
    wins.  w measures both, from the ring 1 and 2 entries y_j of the fit's
    neighbourhood of point x (the same points in serial and in parallel)
    and the cotangent's H_c, K_c and unit normal n:
    \verbatim
        a   = mean_{ring 1} y_j - x,   b = mean_{ring 2} y_j - x
        s^2 = mean_{ring 2} |y_j - x|^2
        I^2 = |(1 - n n).(b - alpha a)|^2/s^2
        u   = H_c^2 - K_c = (k1 - k2)^2/4,   v = H_c^2,   e = 1e-4/s^2
        rho = u^2/(u^2 + v^2 + e^2)
        g   = I^2 rho
        w   = S((g - lower)/(upper - lower)),   S(t) = 3 t^2 - 2 t^3 on [0, 1]
    \endverbatim
    The ring centroids' offsets a and b grow with the square of the ring's
    radius on a smoothly graded lattice, b = alpha a to second order with
    alpha the ratio of mean xi xi^T over ring 2 and ring 1 of the lattice:
    11/3 for the square (quads: 8 and 16 points in rings 1 and 2), 7/2
    for the triangular (triangles: 6 and 12), 3.6 otherwise.  So I is
    the part of the ring's asymmetry that is not smooth: measured below
    0.002 on the structured tori, triangles and quads, and the interior of
    the catenoid, 0.04 median (0.009 at the tenth percentile) on the gmsh
    torus, up to 0.4 at a ring cut by an open boundary.  rho is the
    anisotropy of the curvature (0 where umbilic, 1 on a minimal surface).
    A point without a fit (too few samples) or without ring 2 has w = 0.

    A_M and N_M are the cotangent's (they pair with its Laplacian): the
    node's area and unit normal are those of the cotangent estimator.  w
    is a C1 function of the points (the fit's neighbourhood entries, the
    cotangent's H, K and normal), and the reverse sweep is exact: the
    fit's and the cotangent's sweeps seeded with w dC/dH and
    (1 - w) dC/dH (K likewise), plus dC/dw (H_fit - H_cot) dC/dH +
    (K_fit - K_cot) dC/dK through g to the entries, H_c, K_c and n.  The
    fit is evaluated only where w > 0.

Usage
    \verbatim
    estimator       blended;
    blendedCoeffs
    {
        scheme      voronoi;    // the cotangent's area scheme
        rings       3;          // the fit's rings (2-4)
        degree      auto;       // the fit's degree: auto, 2, 3 or 4
        lower       2e-6;       // w = 0 for g <= lower
        upper       2e-5;       // w = 1 for g >= upper
    }
    \endverbatim

    \table
        Property | Description                                   | Required | Default
        scheme   | the cotangent's area scheme (areaScheme)       | no       | voronoi
        rings    | the fit's largest ring (2-4; ring 2 enters w)  | no       | 3
        degree   | the fit's degree: auto or 2-4 (fitted)         | no       | auto
        lower    | g below which w = 0 (>= 0)                     | no       | 2e-6
        upper    | g above which w = 1 (> lower)                  | no       | 2e-5
    \endtable

SourceFiles
    blended.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureEstimators_blended_H
#define curvatureEstimators_blended_H

#include "fitted.H"
#include "cotangent.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureEstimators
{

/*---------------------------------------------------------------------------*\
                           Class blended Declaration
\*---------------------------------------------------------------------------*/

class blended
:
    public curvatureEstimator
{
    // Private Data


        //- The anisotropy's curvature floor times s^2
        static const scalar flatness;

        //- Added to c^4 (the flat surface's)
        static const scalar resolutionFloor;

        //- The coefficients (blendedCoeffs), checked
        dictionary coeffs_;

        //- r below which w = 0, above which w = 1
        scalar lower_;
        scalar upper_;

        //- The two estimators, run on this one's sums and normals
        //  (their steps change their state in the const steps)
        mutable fitted fit_;
        mutable cotangent cot_;


    // The last estimate()

        const curvatureSurface* surface_;

        //- The weight, and the two estimates
        mutable scalarField w_;
        mutable scalarField Hfit_;
        mutable scalarField Kfit_;
        mutable scalarField Hcot_;
        mutable scalarField Kcot_;

        //- Points with a fit (w > 0 there)
        mutable boolList withFit_;


    // Private Member Functions

        //- blendedCoeffs of dict, its keywords and rings checked
        static dictionary checkedCoeffs(const dictionary& dict);

        //- The construction dictionaries of the members
        static dictionary fittedDict(const dictionary& coeffs);
        static dictionary cotangentDict(const dictionary& coeffs);

        //- r at point i from the fit's entries and the cotangent's H, K
        //  and unit normal; with dCdr nonzero its adjoint is added to
        //  dCdH, dCdK, dCdNormal and (with dCdEntries non-null) to the
        //  entries' adjoint.  False without ring 2.
        bool indicator
        (
            const label pointi,
            const vector& normal,
            const scalar H,
            const scalar K,
            scalar& r,
            const scalar dCdr = 0,
            scalar* dCdH = nullptr,
            scalar* dCdK = nullptr,
            vector* dCdNormal = nullptr,
            vectorField* dCdEntries = nullptr
        ) const;

        //- alpha: the ratio of the ring centroids' offsets on the lattice
        //  whose rings 1 and 2 have n1 and n2 points
        static scalar lattice(const label n1, const label n2);

        //- w(r) and dw/dr
        scalar weight(const scalar r, scalar& dwdr) const;


protected:

    // What the estimator provides (curvatureEstimator)

        virtual void accumulate
        (
            const curvatureSurface& surface,
            const surfaceGeometry& geometry,
            const pointField& points,
            fieldBundle& ownSums
        );

        virtual void curvatures
        (
            const boolList& wanted,
            scalarField& H,
            scalarField& K
        ) const;

        virtual void curvaturesAdjoint
        (
            const boolList& wanted,
            const scalarField& dCdH,
            const scalarField& dCdK,
            vectorField& dCdUnitNormal,
            scalarField& dCdArea,
            fieldBundle& dCdOwnSums
        ) const;

        virtual void accumulateAdjoint
        (
            const curvatureSurface& surface,
            const surfaceGeometry& geometry,
            const pointField& points,
            const scalarField& dCdArea,
            const vectorField& dCdNormalSum,
            vectorField& dCdx
        ) const;


public:

    //- Runtime type information
    TypeName("blended");


    // Constructors

        explicit blended(const dictionary& dict);


    // Member Functions

        virtual wordList keywords() const;

        virtual string description() const;

        //- The weight of the fit at each point in the last estimate()
        const scalarField& weights() const { return w_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace curvatureEstimators
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
