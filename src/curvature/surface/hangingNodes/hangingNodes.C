/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "hangingNodes.H"
#include "DynamicList.H"
#include "HashTable.H"
#include "Hash.H"
#include <cmath>
#include <queue>
#include <vector>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

// Far above round-off of a midpoint (1e-16) and far below any curved
// wall's sagitta at a resolution anyone meshes (1e-8 of the chord is the
// sagitta of a chord of 2.8e-4 rad on a circle)
const Foam::scalar Foam::hangingNodes::collinearTolerance = 1e-8;

// A reflex corner turns by a finite angle (90 degrees where fine faces of a
// partial refinement meet); a collinear point's turn is of order
// collinearTolerance, a curved convex face's corners turn the other way
const Foam::scalar Foam::hangingNodes::reflexTolerance = 1e-6;


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- The position of point in a polygon (-1 if absent), and its count
static label findCorner(const UList<label>& poly, const label pointi, label& n)
{
    label at = -1;
    n = 0;
    forAll(poly, i)
    {
        if (poly[i] == pointi)
        {
            at = i;
            ++n;
        }
    }
    return at;
}


//- The union of polygons whose shared edges run opposite ways: what is
//  left of their half-edges as one cycle from start; false where that is
//  not one simple cycle through every point of the polygons
static bool mergePolygons
(
    const UList<DynamicList<label>>& polys,
    const labelUList& which,
    const label start,
    DynamicList<label>& merged
)
{
    HashTable<label, labelPair, Hash<labelPair>> halfEdges;
    DynamicList<label> allPoints;
    for (const label q : which)
    {
        const DynamicList<label>& poly = polys[q];
        forAll(poly, i)
        {
            const labelPair e(poly[i], poly[(i + 1) % poly.size()]);
            const labelPair opposite(e.second(), e.first());
            if (!halfEdges.erase(opposite))
            {
                halfEdges.insert(e, 1);
            }
            if (!allPoints.found(poly[i]))
            {
                allPoints.append(poly[i]);
            }
        }
    }

    // Each point of the cycle has one outgoing half-edge
    HashTable<label, label, Hash<label>> next;
    forAllConstIters(halfEdges, iter)
    {
        if (!next.insert(iter.key().first(), iter.key().second()))
        {
            return false;
        }
    }
    merged.clear();
    label pointi = start;
    do
    {
        const auto iter = next.cfind(pointi);
        if (!iter.found() || merged.size() > next.size())
        {
            return false;
        }
        merged.append(pointi);
        pointi = *iter;
    }
    while (pointi != start);

    return merged.size() == next.size() && merged.size() == allPoints.size();
}


//- True where every component is finite (tested before any arithmetic:
//  inf - inf and comparisons with NaN trap under FOAM_SIGFPE)
static bool finitePoint(const point& p)
{
    return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}


//- True where no corner of the polygon turns against its area vector by
//  more than tolerance (the sine of the turn): a reflex corner means the
//  fine faces merged do not make up a whole coarse face
static bool convexPolygon
(
    const UList<label>& poly,
    const pointField& points,
    const scalar tolerance
)
{
    const label n = poly.size();
    for (const label pointi : poly)
    {
        if (!finitePoint(points[pointi]))
        {
            return false;
        }
    }
    // The area vector about the first point (no cancellation of large
    // coordinates)
    const point& origin = points[poly[0]];
    vector normal(Zero);
    for (label i = 1; i < n - 1; ++i)
    {
        normal += (points[poly[i]] - origin) ^ (points[poly[i + 1]] - origin);
    }
    const scalar magNormal = mag(normal);
    if (!(magNormal > 0))
    {
        return false;
    }
    normal /= magNormal;
    for (label i = 0; i < n; ++i)
    {
        const vector u = points[poly[i]] - points[poly[(i + n - 1) % n]];
        const vector v = points[poly[(i + 1) % n]] - points[poly[i]];
        const scalar scale = mag(u)*mag(v);
        if (!(scale > 0) || ((u ^ v) & normal) < -tolerance*scale)
        {
            return false;
        }
    }
    return true;
}

} // End namespace Foam


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::hangingNodes::search
(
    const UList<face>& faces,
    const pointField& points,
    const boolUList& excluded,
    const otherParts& elsewhere,
    label& failed,
    bool& unmergeable
)
{
    // Sizes the compiler sees non-negative (no -Walloc-size-larger-than)
    const label nFaces = max(faces.size(), label(0));
    const label nPoints = max(points.size(), label(0));
    unmergeable = false;

    const bool decomposed = elsewhere.nodes.size() > 0;
    const auto nodeElsewhere = [&](const label pointi)
    {
        return decomposed && elsewhere.nodes[pointi];
    };

    List<DynamicList<label>> polys(nFaces);
    forAll(faces, facei)
    {
        polys[facei] = faces[facei];
    }
    boolList alive(nFaces, true);
    boolList mergedPoly(nFaces, false);

    // The polygons at each point, the merged ones appended (stale entries
    // are skipped)
    List<DynamicList<label>> pointPolys(nPoints);
    forAll(faces, facei)
    {
        for (const label pointi : faces[facei])
        {
            pointPolys[pointi].append(facei);
        }
    }

    // The neighbours of h in a polygon it lies straight in (false: none)
    const auto chordIn = [&](const label p, const label h, labelPair& ends)
    {
        label count = 0;
        const label at = findCorner(polys[p], h, count);
        const label m = polys[p].size();
        if (at < 0)
        {
            return false;
        }
        ends = labelPair(polys[p][(at + m - 1) % m], polys[p][(at + 1) % m]);
        return onChord(polys[p], at, points);
    };

    boolList dropped(nPoints, false);
    DynamicList<label> nodes;
    DynamicList<labelPair> ends;
    DynamicList<label> straight;
    DynamicList<label> others;
    DynamicList<label> merged;

    // A point of no other face than a merged one, or whose faces elsewhere
    // make it no vertex of one (the centre of a quad refined 2 x 2)
    const auto alone = [&](const label h, const label q)
    {
        if (decomposed && elsewhere.faces[h])
        {
            return false;
        }
        for (const label p : pointPolys[h])
        {
            label count = 0;
            if (p != q && alive[p] && findCorner(polys[p], h, count) >= 0)
            {
                return false;
            }
        }
        return true;
    };

    // The candidates are taken in the order of their positions (x, then
    // y, then z), not of the faces: where two compete for a fine face the
    // same one wins whatever the numbering, on every processor that has
    // them as in serial
    const auto after = [&](const label a, const label b)
    {
        const point& pa = points[a];
        const point& pb = points[b];
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (pa[d] != pb[d])
            {
                return pa[d] > pb[d];
            }
        }
        return a > b;
    };
    std::priority_queue<label, std::vector<label>, decltype(after)>
        queue(after);
    boolList queued(nPoints, false);
    const auto offer = [&](const label q)
    {
        const DynamicList<label>& poly = polys[q];
        forAll(poly, i)
        {
            const label h = poly[i];
            if
            (
                !queued[h] && !excluded[h] && !dropped[h]
             && (nodeElsewhere(h) || onChord(poly, i, points))
            )
            {
                queued[h] = true;
                queue.push(h);
            }
        }
    };
    forAll(polys, q)
    {
        offer(q);
    }

    while (!queue.empty())
    {
        const label h = queue.top();
        queue.pop();
        queued[h] = false;
        if (excluded[h] || dropped[h])
        {
            continue;
        }

        // The face it is taken in: one it lies straight in (in a merged
        // face only a point of no other face: a node on an open end
        // between two fine faces); a node from another part in any face
        // (its chord is then found once its fine faces are merged)
        label q = -1;
        labelPair chord;
        bool onChord = false;
        for (const label p : pointPolys[h])
        {
            if
            (
                alive[p] && chordIn(p, h, chord)
             && (!mergedPoly[p] || nodeElsewhere(h) || alone(h, p))
            )
            {
                q = p;
                onChord = true;
                break;
            }
        }
        for (const label p : pointPolys[h])
        {
            label count = 0;
            if
            (
                q < 0 && nodeElsewhere(h) && alive[p]
             && findCorner(polys[p], h, count) >= 0
            )
            {
                q = p;
            }
        }
        if (q < 0)
        {
            continue;
        }

        // The faces of h: those it is straight in, the others
        straight.clear();
        others.clear();
        for (const label p : pointPolys[h])
        {
            label count = 0;
            const label at = findCorner(polys[p], h, count);
            if (!alive[p] || at < 0 || straight.found(p) || others.found(p))
            {
                continue;
            }
            const DynamicList<label>& pp = polys[p];
            const label m = pp.size();
            if (count > 1 || m < 4)
            {
                // h twice in a face, or a face left with 2 points
                failed = h;
                return false;
            }
            labelPair inP;
            (chordIn(p, h, inP) ? straight : others).append(p);
        }

        // Fine faces here and on another processor: their union
        // would span the two
        if (others.size() && decomposed && elsewhere.fineFaces[h])
        {
            failed = h;
            return false;
        }

        if (others.size() > 1)
        {
            if
            (
                !mergePolygons(polys, others, h, merged)
             || !convexPolygon(merged, points, reflexTolerance)
            )
            {
                failed = h;
                unmergeable = true;
                return false;
            }
            polys[others[0]] = merged;
            mergedPoly[others[0]] = true;
            for (label k = 1; k < others.size(); ++k)
            {
                alive[others[k]] = false;
                polys[others[k]].clear();
            }
            for (const label pointi : merged)
            {
                pointPolys[pointi].append(others[0]);
            }
            straight.append(others[0]);
        }
        else if (others.size() == 1)
        {
            straight.append(others[0]);
        }

        // A node from another part, met in a fine face: its chord
        // is here once the fine faces are one
        if (!onChord)
        {
            bool found = false;
            for (const label p : straight)
            {
                found = found || chordIn(p, h, chord);
            }
            if (!found)
            {
                failed = h;
                return false;
            }
        }

        for (const label p : straight)
        {
            label count = 0;
            const label at = findCorner(polys[p], h, count);
            if (polys[p].size() < 4)
            {
                failed = h;
                return false;
            }
            polys[p].remove(at);
        }

        dropped[h] = true;
        nodes.append(h);
        ends.append(chord);
        for (const label p : straight)
        {
            offer(p);
        }
    }

    nodes_.transfer(nodes);
    chordEnds_.transfer(ends);
    conformingFaces_.clear();
    if (nodes_.size())
    {
        DynamicList<face> conforming(nFaces);
        forAll(polys, q)
        {
            if (alive[q])
            {
                conforming.append(face(polys[q]));
            }
        }
        conformingFaces_.transfer(conforming);
    }

    // Collinear points left alone
    DynamicList<label> rejected;
    forAll(polys, q)
    {
        const DynamicList<label>& poly = polys[q];
        forAll(poly, i)
        {
            const label h = poly[i];
            if
            (
                excluded[h] && !rejected.found(h)
             && onChord(poly, i, points)
            )
            {
                rejected.append(h);
            }
        }
    }
    rejected_.transfer(rejected);
    return true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::hangingNodes::hangingNodes
(
    const UList<face>& faces,
    const pointField& points,
    const boolUList& allowed,
    const otherParts& elsewhere
)
{
    boolList excluded(max(points.size(), label(0)));
    forAll(excluded, pointi)
    {
        excluded[pointi] = !allowed[pointi];
    }

    // A node whose faces do not merge is left alone and the search made
    // again without it (each round excludes one more point: it ends)
    DynamicList<label> failed;
    DynamicList<label> unmerged;
    label failedPoint = -1;
    bool unmergeable = false;
    while
    (
        !search(faces, points, excluded, elsewhere, failedPoint, unmergeable)
    )
    {
        excluded[failedPoint] = true;
        failed.append(failedPoint);
        if (unmergeable)
        {
            unmerged.append(failedPoint);
        }
    }
    failed_.transfer(failed);
    unmerged_.transfer(unmerged);
}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

bool Foam::hangingNodes::collinear
(
    const point& a,
    const point& h,
    const point& b
)
{
    if (!finitePoint(a) || !finitePoint(h) || !finitePoint(b))
    {
        return false;
    }
    const vector chord = b - a;
    const scalar length2 = magSqr(chord);
    if (!(length2 > 0))
    {
        return false;
    }
    const scalar t = ((h - a) & chord)/length2;
    const vector off = (h - a) - t*chord;
    return
        t > collinearTolerance && t < 1 - collinearTolerance
     && magSqr(off) < sqr(collinearTolerance)*length2;
}

bool Foam::hangingNodes::onChord
(
    const UList<label>& poly,
    const label i,
    const pointField& points
)
{
    const label n = poly.size();
    return collinear
    (
        points[poly[(i + n - 1) % n]], points[poly[i]],
        points[poly[(i + 1) % n]]
    );
}


// ************************************************************************* //
