/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    Neighbourhoods sampled from analytic surfaces for Test-jetFit: a
    hexagonal lattice of spacing h (rings 1-4 by hexagonal distance, 61
    points) in the tangent plane at a surface point, each point moved by a
    random offset of up to `jitter` h (a fixed pattern per seed, so that
    the same neighbourhood shrinks with h), turned by a random angle,
    lifted onto the surface through its parametrisation (the offsets taken
    through G^-1/2, G the metric at the point: an isometry there), with
    optional Gaussian noise of standard deviation `noise` h per coordinate.

    The exact H and K at the centre follow from the parametrisation's
    first and second derivatives, with the normal n = x_a x x_b/|x_a x x_b|
    as orientation: H = (E N - 2 F M + G L)/(2 (E G - F^2)), L = x_aa . n,
    ..., positive where the surface bends towards n (the kernel's sign).

\*---------------------------------------------------------------------------*/

#ifndef sampling_H
#define sampling_H

#include "pointField.H"
#include "labelList.H"
#include "Random.H"
#include "FixedList.H"
#include "vector2D.H"
#include "mathematicalConstants.H"
#include <functional>

namespace Foam
{
namespace jetFitTest
{

//- x, x_a, x_b, x_aa, x_ab, x_bb at parameters (a, b)
typedef FixedList<vector, 6> surfaceDerivatives;

struct analyticSurface
{
    word name;
    std::function<surfaceDerivatives(scalar, scalar)> derivatives;
    scalar a0;
    scalar b0;
};


//- The test surfaces at their test points
inline List<analyticSurface> testSurfaces()
{
    const auto sphere = [](scalar t, scalar p)
    {
        const scalar st = ::sin(t), ct = ::cos(t);
        const scalar sp = ::sin(p), cp = ::cos(p);
        surfaceDerivatives d;
        d[0] = vector(st*cp, st*sp, ct);
        d[1] = vector(ct*cp, ct*sp, -st);
        d[2] = vector(-st*sp, st*cp, 0);
        d[3] = -d[0];
        d[4] = vector(-ct*sp, ct*cp, 0);
        d[5] = vector(-st*cp, -st*sp, 0);
        return d;
    };
    // Torus R = 2, r = 1: u around the axis, v around the tube
    const auto torus = [](scalar u, scalar v)
    {
        const scalar R = 2, r = 1;
        const scalar su = ::sin(u), cu = ::cos(u);
        const scalar sv = ::sin(v), cv = ::cos(v);
        const scalar rho = R + r*cv;
        surfaceDerivatives d;
        d[0] = vector(rho*cu, rho*su, r*sv);
        d[1] = vector(-rho*su, rho*cu, 0);
        d[2] = vector(-r*sv*cu, -r*sv*su, r*cv);
        d[3] = vector(-rho*cu, -rho*su, 0);
        d[4] = vector(r*sv*su, -r*sv*cu, 0);
        d[5] = vector(-r*cv*cu, -r*cv*su, -r*sv);
        return d;
    };
    const auto saddle = [](scalar x, scalar y)
    {
        surfaceDerivatives d;
        d[0] = vector(x, y, 0.5*(x*x - y*y));
        d[1] = vector(1, 0, x);
        d[2] = vector(0, 1, -y);
        d[3] = vector(0, 0, 1);
        d[4] = vector(0, 0, 0);
        d[5] = vector(0, 0, -1);
        return d;
    };
    const auto catenoid = [](scalar u, scalar t)
    {
        const scalar ch = ::cosh(u), sh = ::sinh(u);
        const scalar ct = ::cos(t), st = ::sin(t);
        surfaceDerivatives d;
        d[0] = vector(ch*ct, ch*st, u);
        d[1] = vector(sh*ct, sh*st, 1);
        d[2] = vector(-ch*st, ch*ct, 0);
        d[3] = vector(ch*ct, ch*st, 0);
        d[4] = vector(-sh*st, sh*ct, 0);
        d[5] = vector(-ch*ct, -ch*st, 0);
        return d;
    };
    // The thesis's x(u, v) = (u + v, u - v, u v) (section 2.2)
    const auto uvSurface = [](scalar u, scalar v)
    {
        surfaceDerivatives d;
        d[0] = vector(u + v, u - v, u*v);
        d[1] = vector(1, 1, v);
        d[2] = vector(1, -1, u);
        d[3] = vector(0, 0, 0);
        d[4] = vector(0, 0, 1);
        d[5] = vector(0, 0, 0);
        return d;
    };

    const scalar pi = constant::mathematical::pi;
    return List<analyticSurface>
    ({
        {"sphere", sphere, 1.0, 0.3},
        {"torusOuter", torus, 0.4, 0},
        {"torusInner", torus, 0.4, pi},
        {"torusTop", torus, 0.4, 0.5*pi},
        {"saddle", saddle, 0.3, -0.2},
        {"catenoid", catenoid, 0.3, 0.5},
        {"uvSurface", uvSurface, 1, 1}
    });
}


//- Exact H and K at (a, b), and the unit normal x_a x x_b/|...|
inline void exactCurvature
(
    const surfaceDerivatives& d,
    scalar& H,
    scalar& K,
    vector& normal
)
{
    normal = d[1] ^ d[2];
    normal /= mag(normal);
    const scalar E = d[1] & d[1];
    const scalar F = d[1] & d[2];
    const scalar G = d[2] & d[2];
    const scalar L = d[3] & normal;
    const scalar M = d[4] & normal;
    const scalar N = d[5] & normal;
    H = (E*N - 2*F*M + G*L)/(2*(E*G - F*F));
    K = (L*N - M*M)/(E*G - F*F);
}


//- Unit-spacing lattice offsets of a pattern: rings 0-4, jittered by up
//  to `jitter`, turned by a random angle (the centre stays)
inline void latticePattern
(
    const label seed,
    const scalar jitter,
    List<vector2D>& offsets,
    labelList& rings
)
{
    Random rng(seed);
    const scalar angle = 2*constant::mathematical::pi*rng.sample01<scalar>();
    const scalar c = ::cos(angle), s = ::sin(angle);
    DynamicList<vector2D> o;
    DynamicList<label> r;
    o.append(vector2D(0, 0));
    r.append(0);
    for (label ring = 1; ring <= 4; ++ring)
    {
        for (label i = -ring; i <= ring; ++i)
        {
            for (label j = -ring; j <= ring; ++j)
            {
                if (max(max(mag(i), mag(j)), mag(i + j)) != ring)
                {
                    continue;
                }
                vector2D p(i + 0.5*j, 0.5*::sqrt(3.0)*j);
                const scalar rad = jitter*::sqrt(rng.sample01<scalar>());
                const scalar phi =
                    2*constant::mathematical::pi*rng.sample01<scalar>();
                p += vector2D(rad*::cos(phi), rad*::sin(phi));
                o.append(vector2D(c*p.x() - s*p.y(), s*p.x() + c*p.y()));
                r.append(ring);
            }
        }
    }
    offsets.transfer(o);
    rings.transfer(r);
}


//- The pattern at spacing h on the surface, with noise (standard
//  deviation noise h per coordinate, from noiseSeed; none for 0)
inline pointField sampleNeighbourhood
(
    const analyticSurface& surface,
    const List<vector2D>& offsets,
    const scalar h,
    const scalar noise = 0,
    const label noiseSeed = 0
)
{
    const surfaceDerivatives d0(surface.derivatives(surface.a0, surface.b0));
    // G^-1/2 of the metric: sqrt(G) = (G + sqrt(det) I)/sqrt(tr + 2 sqrt(det))
    const scalar E = d0[1] & d0[1];
    const scalar F = d0[1] & d0[2];
    const scalar G = d0[2] & d0[2];
    const scalar root = ::sqrt(E*G - F*F);
    const scalar t = ::sqrt(E + G + 2*root);
    const scalar s11 = (E + root)/t, s12 = F/t, s22 = (G + root)/t;
    const scalar det = s11*s22 - s12*s12;
    const scalar i11 = s22/det, i12 = -s12/det, i22 = s11/det;

    Random rng(noiseSeed);
    pointField points(offsets.size());
    forAll(offsets, k)
    {
        const scalar ds = h*offsets[k].x();
        const scalar dt = h*offsets[k].y();
        const scalar a = surface.a0 + i11*ds + i12*dt;
        const scalar b = surface.b0 + i12*ds + i22*dt;
        points[k] = surface.derivatives(a, b)[0];
        if (noise > 0)
        {
            for (direction c = 0; c < 3; ++c)
            {
                points[k][c] += noise*h*rng.GaussNormal<scalar>();
            }
        }
    }
    return points;
}

} // End namespace jetFitTest
} // End namespace Foam

#endif

// ************************************************************************* //
