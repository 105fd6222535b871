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
    Foam::curvatureEstimators::blendedCurvature

Description
    Per point, the blend of the jet fits (fitted) and the cotangent
    estimator (cotangent, area scheme voronoi by default) by a smooth
    weight w in [0, 1]:
    \verbatim
        H = w H_fit + (1 - w) H_cot,    K = w K_fit + (1 - w) K_cot
    \endverbatim
    The cotangent estimate is the better one where its errors cancel: on
    a structured grid (its one-ring the smooth image of a regular
    lattice), wherever the surface is umbilic (a sphere: it is nearly
    exact on any inscribed mesh), and on coarse meshes, where the fit's
    error (of high order in the spacing) is still large.  Its error does
    not vanish with the spacing on an irregular ring where the principal
    curvatures differ; there the fit wins once the mesh resolves the
    curvature.  w measures the three, from the ring 1 and 2 entries y_j of
    the fit's neighbourhood of point x (the same points in serial and in
    parallel), the fit's H_f, K_f and the unit normal n (the cotangent's
    n_M):
    \verbatim
        a   = mean_{ring 1} y_j - x,   b = mean_{ring 2} y_j - x
        s^2 = mean_{ring 2} |y_j - x|^2
        I^2 = |(1 - n n).(b - alpha a)|^2/s^2
        u   = H_f^2 - K_f = (k1 - k2)^2/4,   v = H_f^2,   e = 1e-4/s^2
        rho = u^2/(u^2 + v^2 + e^2)
        c   = s^2 (4 H_f^2 - 2 K_f) = s^2 (k1^2 + k2^2)
        r   = I^2 rho/(c^4 + 1e-12)
        w   = S(log(r/lower)/log(upper/lower)),  S(t) = 3 t^2 - 2 t^3 on [0, 1]
    \endverbatim
    (curvatureKernels::ringIndicator and the steps S: blendWeights.H).
    I, the ring's asymmetry that is not smooth: the ring centroids'
    offsets a and b grow with the square of the ring's radius on a
    smoothly graded lattice, b = alpha a to second order, with alpha the
    ratio of mean xi xi^T over ring 2 and over ring 1 of the lattice:
    11/3 for the square (quads: 8 and 16 points in rings 1 and 2), 7/2 for
    the triangular (triangles: 6 and 12), 3.6 otherwise.  It is small on
    structured meshes, larger on unstructured ones and largest at a ring
    cut by an open boundary (its values: doc/estimators.md).  rho, the
    anisotropy of the curvature (0 where umbilic, 1 on a minimal
    surface).  c, the ring's radius in radii of curvature squared: the
    fit's error falls as about c^2 where the cotangent's stays (the gmsh
    tori of the accuracy benchmark), so r compares the cotangent's error
    to the fit's.  The fit's curvature enters w, not the cotangent's: the
    cotangent's is the one in doubt (at a bad ring it can look umbilic).
    That is w_r.  On a structured ring I is nil whether the cotangent is
    good there or not (it is nearly exact on the quad torus and the
    icosphere, far behind the fit on the saddle and the catenoid), so a
    second measure compares the two estimates directly:
    \verbatim
        X   = (T, H^2),   D = |X(H_f, K_f) - X(H_c, K_c)|
        w_s = S(log((D/E)/spreadLower)/log(spreadUpper/spreadLower))
    \endverbatim
    with T = 2 H^2 + 2 max(H^2 - K, 0) the total curvature (eq. 5.7, the
    root clamped as at the outputs) and H^2 beside it
    (curvatureKernels::comparedCurvatures: T alone misses an error of a
    principal curvature that is nil, as along a cylinder's axis, where
    next to a snapped rim the cotangent's H is off and its T nearly
    exact), and E the spread of the fits (adaptiveJetFit: the top-degree
    fits over rings 2 and 3 and the blend),
    \verbatim
        E^2 = E_2^2 + f E_3^2,   f = 1 - (1 - spreadFar) S(log(c_u/c)/log(c_u/c_l))
    \endverbatim
    with E_2^2 = |X - X_2|^2, E_3^2 = |X_2 - X_3|^2 + |X - X_3|^2, c the
    resolution above and c_l, c_u resolutionLower and resolutionUpper:
    where the rings resolve the curvature the 3-ring fit's error is the
    larger by a known factor (a quarter of its part, spreadFar; what that
    gains: doc/estimators.md), where they do not it is what the blend
    risks (the coarse quad torus, whose fit
    is behind the cotangent).  Where the cotangent departs from the fit
    by more than the fits' own scatter, the cotangent is the one in
    error; so too where E = 0, the fits agreeing exactly (a plane, which
    they represent: on a flat wall a dented quadrilateral's folded
    diagonal gives the cotangent a K that the fits do not have), and
    D below VSMALL (1/m^4) is agreement, w_s = 0.  Where the
    cotangent is the better one (a sphere, a cylinder's quads) D is the
    fit's error, of the order of E, and w_s stays near 0.  The weight is
    \verbatim
        q   = A_cot/A_M,   w_q = S((areaUpper - q)/(areaUpper - areaLower))
        w   = 1 - (1 - w_r)(1 - w_q)(1 - w_s)
    \endverbatim
    with A_cot the cotangent's own A_M (its area scheme's, which pairs
    with its Laplacian) and A_M the barycentric one: q = 1 at every point
    of a regular lattice, q <= 0 where the signed Voronoi parts of obtuse
    fans cancel (snapped creases), and there the cotangent's H is no
    estimate.  Where rings 0-2 reach an open boundary the ring is
    one-sided by construction and I does not measure the mesh: there
    \verbatim
        w_r = S((|q - 1| - boundaryLower)/(boundaryUpper - boundaryLower))
    \endverbatim
    the fit where the Voronoi area departs from the lattice's (next to
    the rim of a structured open cylinder q = 1 and the cotangent is
    exact, the fit not; on a snapped one q departs from 1 and the
    cotangent is far off, the fit not: doc/estimators.md).  Where the
    fit's rings reach a feature (a point the constraint flags feature:
    featureAngle, or the geometry's edges) the fit spans the crease and
    the ring is bent by it, not irregular: there w_r = 0, the cotangent,
    whose one-ring faces lie on one side of the crease (on bumpChannel
    the fit is far off one row from the crease and the cotangent exact:
    doc/estimators.md), and w_s = 0 too, as at points flagged nonManifold
    (the fits see the sheets' mean: at touching spheres' common point a
    plane, every fit alike).  w_s = 0 without both fits of the
    spread (fewer samples than a degree-2 fit over ring 2 needs, a fixed
    degree or rings 2).  w_q still applies, with a fit of one side: where
    the fit may enter by it (q < areaUpper) or for want of the cotangent
    (below) and its rings reach a crease, the fit is of the rings up to
    the first that reaches the crease (fitted::ringLimits()), whose
    other side lies a ring beyond it, if that is ring 2 or 3 (ring 1
    has too few samples for a fit) (cells refined next to a crease
    leave obtuse fans of small or negative A_cot: across the crease the
    fit gave H = -1.5 on planar walls, total curvatures up to 39 on
    damBreakWithObstacle's, tests/test_blended.py).
    A point without a fit (too few samples) has w = 0, one without ring
    2 w_r = 0, one without a positive A_cot or with an invalid element of
    the cotangent (a zero-area triangle of a quadrilateral with three
    points on a line, which snappyHexMesh leaves at buildings' corners)
    w = 1 (next to a crease a fit of one side, above); one with neither
    a fit nor a cotangent no value (degenerate), as one of a zero-area
    face.

    The node's A_M and N_M (the checks, the outputs, eq. 6.1) are the
    fit's barycentric ones, positive wherever the faces are; the
    cotangent runs on its own A_cot and N_cot, completed with this
    estimator's sums.  w is a C1 function of the points (the entries,
    H_f, K_f, H_c, K_c, the spread, n and the two areas) but where an
    estimate's H^2 - K crosses 0 (the clamp, a kink of the total
    curvature itself), and the reverse sweep is exact: the fit's and the
    cotangent's sweeps seeded with w dC/dH and (1 - w) dC/dH (K
    likewise), plus dC/dw = (H_f - H_c) dC/dH + (K_f - K_c) dC/dK through
    r to the entries (the counting copy of a point, as the fit), H_f, K_f
    (the fit's seeds) and n_M, through D to H_f, K_f, H_c, K_c and
    through E^2 to the fits of the spread (fitted::spreadAdjoint) and
    through f's resolution c to the entries and H_f, K_f, and through q
    to A_cot and A_M (every copy).  Both estimators are
    evaluated at every point.  The
    feature test is a switch, as it is for the flags and excludeFeatures:
    where a face angle crosses featureAngle during a shape change, w_r of
    the points within the fit's rings of it jumps to 0.

    The default estimator: on the accuracy benchmark's meshes it is ahead
    of the thesis's SGAC wherever the two differ and close to the better
    of its two parts on most meshes, behind the fit on a few (the saddle,
    next to its open edge, where the fits' spread is large; the numbers:
    doc/estimators.md, doc/accuracy.md).

Usage
    \verbatim
    estimator       blended;
    blendedCoeffs
    {
        scheme      voronoi;    // the cotangent's area scheme
        rings       3;          // the fit's rings (2-4)
        degree      auto;       // the fit's degree: auto, 2, 3 or 4
        lower       1e-2;       // w_r = 0 for r <= lower
        upper       1e-1;       // w_r = 1 for r >= upper
        areaLower   0.5;        // w_q = 1 for q <= areaLower
        areaUpper   0.75;       // w_q = 0 for q >= areaUpper
        spreadLower 1;          // w_s = 0 for D <= spreadLower E
        spreadUpper 3;          // w_s = 1 for D >= spreadUpper E
        spreadFar   0.25;       // share of E_3^2 in E^2 where resolved
        resolutionLower 0.0125; // c below which E_3^2 counts spreadFar
        resolutionUpper 0.05;   // c above which E_3^2 counts whole
        boundaryLower 0.01;     // w_r = 0 for |q - 1| <= this at a rim
        boundaryUpper 0.05;     // w_r = 1 for |q - 1| >= this at a rim
        beta        2;          // the fit's blend (fitted, degree auto)
        threshold   1;
        redundancy  3;
        maxDegree   4;
    }
    \endverbatim

    \table
        Property | Description                                   | Required | Default
        scheme   | the cotangent's area scheme (areaScheme)       | no       | voronoi
        rings    | the fit's largest ring (2-4; ring 2 enters w)  | no       | 3
        degree   | the fit's degree: auto or 2-4 (fitted)         | no       | auto
        lower    | r below which w_r = 0 (> 0)                    | no       | 1e-2
        upper    | r above which w_r = 1 (> lower)                | no       | 1e-1
        areaLower | q below which w_q = 1 (> 0)                   | no       | 0.5
        areaUpper | q above which w_q = 0 (> areaLower)           | no       | 0.75
        spreadLower | D/E below which w_s = 0 (> 0)               | no       | 1
        spreadUpper | D/E above which w_s = 1 (> spreadLower)     | no       | 3
        spreadFar | share of E_3^2 where resolved (0 < f <= 1)    | no       | 0.25
        resolutionLower | c below which E_3^2 counts spreadFar (> 0) | no | 0.0125
        resolutionUpper | c above which E_3^2 counts whole (> resolutionLower) | no | 0.05
        boundaryLower | \|q - 1\| below which w_r = 0 where rings 0-2 reach an open boundary (> 0) | no | 0.01
        boundaryUpper | \|q - 1\| above which w_r = 1 there (> boundaryLower) | no | 0.05
        beta, threshold, redundancy, maxDegree | the fit's blend, as fitted's | no | 2, 1, 3, 4
    \endtable

    What each constant does to the accuracy (the others at their
    defaults, each halved and doubled, on both halves of the accuracy
    benchmark): doc/sweep.md, written by tests/benchmarks/accuracy/sweep.py.

SourceFiles
    blendedCurvature.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureEstimators_blendedCurvature_H
#define curvatureEstimators_blendedCurvature_H

#include "fitted.H"
#include "cotangent.H"
#include "blendWeights.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureEstimators
{

/*---------------------------------------------------------------------------*\
                      Class blendedCurvature Declaration
\*---------------------------------------------------------------------------*/

class blendedCurvature
:
    public curvatureEstimator
{
    // Private Data

        //- The coefficients (blendedCoeffs), checked
        dictionary coeffs_;

        //- r below which w = 0, above which w = 1
        scalar lower_;
        scalar upper_;

        //- The area ratio q below which w = 1, above which the area
        //  does not enter w
        scalar areaLower_;
        scalar areaUpper_;

        //- D/E below which w_s = 0, above which w_s = 1
        scalar spreadLower_;
        scalar spreadUpper_;

        //- The share of the spread's 3-ring part where the rings resolve
        //  the curvature, and the resolutions c below which it applies and
        //  above which the part counts whole
        scalar spreadFar_;
        scalar resolutionLower_;
        scalar resolutionUpper_;

        //- |q - 1| below which w_r = 0, above which w_r = 1, where the
        //  rings are cut by an open boundary
        scalar boundaryLower_;
        scalar boundaryUpper_;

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

        //- Points with a fit and a weight
        mutable boolList withFit_;

        //- > 0 at the fit's entries that lie on a feature
        mutable scalarField entryFeatures_;

        //- The cotangent's A_M and N_M (completed with this estimator's
        //  sums), the points where they are positive, and their adjoint
        scalarField cotArea_;
        vectorField cotNormalSum_;
        mutable boolList cotWanted_;

        //- The number of the cotangent's invalid elements at each point
        //  (completed as the sums are): no cotangent there
        scalarField cotInvalid_;
        mutable scalarField dCdCotArea_;
        mutable vectorField dCdCotNormalSum_;


    // Private Member Functions

        //- blendedCoeffs of dict, its keywords and rings checked
        static dictionary checkedCoeffs(const dictionary& dict);

        //- Read lower and upper (their defaults on entry) from the
        //  entries lowerKey and upperKey; FatalIOError unless 0 < lower
        //  < upper
        static void readBounds
        (
            const dictionary& coeffs,
            const word& lowerKey,
            const word& upperKey,
            scalar& lower,
            scalar& upper
        );

        //- The construction dictionaries of the members (the fit's
        //  rings, degree and blend entries forwarded)
        static dictionary fittedDict(const dictionary& coeffs);
        static dictionary cotangentDict(const dictionary& coeffs);

        //- The ring indicator of point i (r and the resolution c) from
        //  the fit's entries of rings 0-2, the unit normal and the fit's
        //  H and K
        curvatureKernels::ringIndicator indicatorAt
        (
            const label pointi,
            const vector& normal,
            const scalar H,
            const scalar K
        ) const;

        //- q at point i: the cotangent's A_M over the barycentric A_M
        scalar areaRatio(const label pointi) const;

        //- w(r) and dw/dr
        scalar weight(const scalar r, scalar& dwdr) const;

        //- The area's weight w_q(q) and dw_q/dq at point i, q the ratio
        //  of the cotangent's A_M to the barycentric A_M
        scalar areaWeight(const label pointi, scalar& dwdq) const;

        //- w_s at point i, from the difference D of the two estimates'
        //  compared measures (T, H^2) and the fits' spread E
        //  (fitted::spreads(), its 3-ring part weighed by the resolution
        //  c), and its derivatives
        //  in H_fit, K_fit, H_cot, K_cot, the spread's parts and c; 0
        //  without the spread, at nonManifold points and where a feature
        //  cuts the rings
        scalar spreadWeight
        (
            const label pointi,
            const vector& normal,
            scalar& dwdHfit,
            scalar& dwdKfit,
            scalar& dwdHcot,
            scalar& dwdKcot,
            FixedList<scalar, 2>& dwdSpread,
            scalar& dwdResolution
        ) const;

        //- Whether rings 0-2 of point i reach an open boundary
        bool cutByBoundary(const label pointi) const;

        //- Whether the fit's rings of point i reach a feature
        bool cutByFeature(const label pointi) const;

        //- The first ring of point i with a feature's entry (the rings
        //  of a fit of one side); the fit's largest where none has one,
        //  where ring 1 has (too few samples) or the point is on a
        //  feature itself
        label firstRingOnFeature(const label pointi) const;

        //- w_r at a point cut by a boundary, from |q - 1|, and dw_r/dq
        scalar boundaryWeight(const label pointi, scalar& dwdq) const;

        //- w_r at point i: from the indicator r (withIndicator, dw_r/dr)
        //  or, where a boundary cuts the rings, from q (dw_r/dq); 0
        //  without ring 2 and where a feature cuts the rings
        scalar ringWeight
        (
            const label pointi,
            const vector& normal,
            scalar& r,
            scalar& dwdr,
            scalar& dwdq,
            bool& withIndicator
        ) const;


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

        //- The fit's diagnostics, its share the weight w
        virtual void diagnose(pointDiagnostics& diagnostics) const;


public:

    //- Runtime type information
    TypeName("blended");


    // Constructors

        explicit blendedCurvature(const dictionary& dict);


    // Member Functions

        virtual wordList keywords() const;

        virtual string description() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace curvatureEstimators
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
