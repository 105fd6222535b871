/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    Test-surfaceNeighbourhoods

Description
    Checks of the k-ring neighbourhoods (surfaceNeighbourhoods) of a
    surface file (serial) or of patches of a case (serial or parallel):

        Test-surfaceNeighbourhoods -surface sphere.obj -rings 3 -write r.txt
        mpirun -np 2 Test-surfaceNeighbourhoods -patches '(floor)' \
            -rings 4 -write rings -parallel

    - every point's first entry is the point itself, exactly, and its
      entries come ring by ring;
    - positions() makes one exchange (pointSynchroniser's counts, also in
      serial where no data moves), positionsAdjoint() two;
    - the adjoint is the transpose of the positions' (affine) map:
      <y(x + d) - y(x), g> = <d, positionsAdjoint(g)> over the points
      (each once), for random g and a random displacement d consistent
      over the copies of a point (relative 1e-11: round-off of sums of
      products over every entry);
    - central differences of f = sum over the points (each once) of the
      squared distances to their rings 1 and 2 at sampled points against
      <positionsAdjoint(df/dy), direction> (f is quadratic, so central
      differences are exact but for round-off: 1e-6 of the largest
      derivative);
    - no whole-mesh edge addressing is built (patches).

    With -write, every local point's rings (the point, then one line per
    entry: ring, position, source kind) go to the file (with .<processor>
    in parallel) for the pytest comparisons (tests/test_neighbourhoods.py).
    Prints one line per check and "N passed, M failed"; exits non-zero if
    any failed.

\*---------------------------------------------------------------------------*/

#include "programSurface.H"
#include "Random.H"
#include "OFstream.H"
#include "unitChecks.H"

using namespace Foam;
using namespace Foam::unitChecks;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- f = sum over the counted points of the squared distances to their rings
//  1 .. nRings, and df/d(entry position) if asked for
static scalar ringFunction
(
    const curvatureSurface& surface,
    const surfaceNeighbourhoods& rings,
    const label nRings,
    const pointField& y,
    vectorField* dfdy = nullptr
)
{
    const boolList& counted = surface.synchroniser().counted();
    if (dfdy)
    {
        dfdy->setSize(y.size());
        *dfdy = Zero;
    }
    scalar f = 0;
    forAll(counted, pointi)
    {
        if (!counted[pointi])
        {
            continue;
        }
        const label self = rings.start(pointi);
        for (label e = self + 1; e < rings.ringEnd(pointi, nRings); ++e)
        {
            const vector d = y[e] - y[self];
            f += magSqr(d);
            if (dfdy)
            {
                (*dfdy)[e] += 2*d;
                (*dfdy)[self] -= 2*d;
            }
        }
    }
    return returnReduce(f, sumOp<scalar>());
}


//- A displacement of the points given at the counted copies, carried to
//  every copy (rotated where a cyclic rotates)
static void spread(const curvatureSurface& surface, vectorField& d)
{
    const boolList& counted = surface.synchroniser().counted();
    forAll(d, pointi)
    {
        if (!counted[pointi])
        {
            d[pointi] = Zero;
        }
    }
    surface.synchroniser().sumCopies(d);
}


static void writeRings
(
    const fileName& file,
    const curvatureSurface& surface,
    const surfaceNeighbourhoods& rings,
    const pointField& y
)
{
    OFstream os(file);
    os.precision(17);
    const boolList& counted = surface.synchroniser().counted();
    forAll(counted, pointi)
    {
        const point& p = y[rings.start(pointi)];
        os  << "point " << label(counted[pointi]) << ' ' << p.x() << ' '
            << p.y() << ' ' << p.z() << nl;
        for (label e = rings.start(pointi); e < rings.start(pointi + 1); ++e)
        {
            const char kind =
                rings.isMirrored(e) ? 'M'
              : rings.isMapped(e) ? 'T'
              : rings.isHalo(e) ? 'H'
              : 'L';
            os  << "ring " << rings.ring(pointi, e) << ' ' << y[e].x() << ' '
                << y[e].y() << ' ' << y[e].z() << ' ' << kind << nl;
        }
    }
}


int main(int argc, char *argv[])
{
    argList::addNote("Checks of the k-ring neighbourhoods of a surface");
    argList::noBanner();
    argList::noFunctionObjects();
    programSurface::addOptions();
    argList::addOption("rings", "k", "The number of rings (default 2)");
    argList::addOption("write", "file", "Write every point's rings");

    #include "setRootCase.H"

    const label nRings = args.getOrDefault<label>("rings", 2);

    const programSurface input(args);
    const autoPtr<curvatureSurface> surfacePtr(input.build());
    const pointField points(input.points(*surfacePtr));
    const curvatureSurface& surface = *surfacePtr;
    const pointSynchroniser& synchroniser = surface.synchroniser();
    const surfaceNeighbourhoods& rings = surface.neighbourhoods(nRings, points);
    const label nPoints = surface.nPoints();

    Info<< "Neighbourhoods of " << nRings << " rings: "
        << returnReduce(rings.nEntries(), sumOp<label>()) << " entries, "
        << returnReduce(rings.nHaloPoints(), sumOp<label>())
        << " halo points" << nl;

    // The positions, in one exchange
    synchroniser.resetCounts();
    pointField y;
    rings.positions(points, y);
    check
    (
        "the positions take one exchange",
        synchroniser.counts().pointExchanges == 1
     && synchroniser.counts().haloExchanges == 1
     && synchroniser.counts().edgeExchanges == 0
     && synchroniser.counts().reductions == 0
    );

    bool selfFirst = true;
    bool ringByRing = true;
    for (label pointi = 0; pointi < nPoints; ++pointi)
    {
        const label self = rings.start(pointi);
        selfFirst =
            selfFirst && y[self] == points[pointi]
         && rings.ringEnd(pointi, 0) == self + 1 && !rings.isMapped(self);
        for (label ring = 1; ring <= nRings; ++ring)
        {
            ringByRing =
                ringByRing
             && rings.ringEnd(pointi, ring) >= rings.ringEnd(pointi, ring - 1);
        }
        ringByRing =
            ringByRing
         && rings.ringEnd(pointi, nRings) == rings.start(pointi + 1);
    }
    check
    (
        "every point's first entry is the point itself",
        returnReduce(selfFirst, andOp<bool>())
    );
    check
    (
        "the entries come ring by ring",
        returnReduce(ringByRing, andOp<bool>())
    );

    // The adjoint is the transpose of the map
    {
        Random random(1234 + Pstream::myProcNo());
        vectorField g(y.size());
        for (vector& v : g)
        {
            v = random.sample01<vector>() - 0.5*vector::one;
        }
        vectorField d(nPoints);
        for (vector& v : d)
        {
            v = random.sample01<vector>() - 0.5*vector::one;
        }
        spread(surface, d);

        pointField yMoved;
        rings.positions(points + d, yMoved);
        const scalar lhs =
            gSum((yMoved - y) & g);

        synchroniser.resetCounts();
        const tmp<vectorField> dCdx(rings.positionsAdjoint(g));
        check
        (
            "the adjoint takes two exchanges",
            synchroniser.counts().pointExchanges == 2
         && synchroniser.counts().haloExchanges == 1
        );
        scalar rhs = 0;
        const boolList& counted = synchroniser.counted();
        forAll(counted, pointi)
        {
            if (counted[pointi])
            {
                rhs += d[pointi] & dCdx()[pointi];
            }
        }
        reduce(rhs, sumOp<scalar>());
        const scalar scale = max(mag(lhs), mag(rhs));
        check
        (
            "<y(x + d) - y(x), g> = <d, positionsAdjoint(g)>",
            lhs/scale, rhs/scale, 1e-11
        );
    }

    // Central differences of a function of the rings
    {
        vectorField dfdy;
        ringFunction(surface, rings, min(nRings, label(2)), y, &dfdy);
        const tmp<vectorField> tgradient(rings.positionsAdjoint(dfdy));
        const vectorField& gradient = tgradient();
        const scalar largest =
            returnReduce(max(mag(gradient)), maxOp<scalar>());

        const globalIndex& owned = surface.numbering().ownedIndex();
        const label nTotal = owned.size();
        const label nSamples = min(nTotal, label(40));
        const scalar h = 1e-4;
        scalar worst = 0;
        for (label sample = 0; sample < nSamples; ++sample)
        {
            const label globalId = (sample*nTotal)/nSamples;
            const vector direction
            (
                vector(1, 2, 3) + vector(sample % 3, sample % 5, sample % 7)
            );
            const vector unit(direction/mag(direction));

            vectorField d(nPoints, Zero);
            scalar analytic = 0;
            if (owned.isLocal(globalId))
            {
                const label pointi =
                    surface.numbering().ownedPoints()[owned.toLocal(globalId)];
                d[pointi] = h*unit;
                analytic = gradient[pointi] & unit;
            }
            reduce(analytic, sumOp<scalar>());
            spread(surface, d);

            pointField yPlus, yMinus;
            rings.positions(points + d, yPlus);
            rings.positions(points - d, yMinus);
            const scalar fd =
                (
                    ringFunction(surface, rings, min(nRings, label(2)), yPlus)
                  - ringFunction(surface, rings, min(nRings, label(2)), yMinus)
                )/(2*h);
            worst = max(worst, mag(fd - analytic)/largest);
        }
        check
        (
            "central differences of the squared ring distances",
            0, worst, 1e-6
        );
    }

    if (input.mesh())
    {
        check
        (
            "no whole-mesh edge addressing",
            !returnReduce
            (
                input.mesh()->hasEdges() || input.mesh()->hasPointEdges(),
                orOp<bool>()
            )
        );
    }

    fileName file;
    if (args.readIfPresent("write", file))
    {
        if (Pstream::parRun())
        {
            file = args.rootPath()/args.globalCaseName()/file
              + '.' + Foam::name(Pstream::myProcNo());
        }
        writeRings(file, surface, rings, y);
    }

    return summary();
}

// ************************************************************************* //
