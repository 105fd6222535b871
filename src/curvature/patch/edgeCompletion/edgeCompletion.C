/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "edgeCompletion.H"
#include "SubField.H"
#include "curvatureFlags.H"
#include "patchPointSynchroniser.H"
#include "globalMeshData.H"
#include "symmetryPlanePolyPatch.H"
#include "symmetryPolyPatch.H"
#include "emptyPolyPatch.H"
#include "wedgePolyPatch.H"
#include "processorPolyPatch.H"
#include "EdgeMap.H"
#include "bitSet.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

namespace Foam
{

//- The role of a patch at the edge of the surface: a curvatureFlags bit,
//  or 0 where the wall just ends (or continues through a coupling)
static label patchRole(const polyPatch& pp)
{
    if (isA<symmetryPlanePolyPatch>(pp) || isA<symmetryPolyPatch>(pp))
    {
        return curvatureFlags::symmetry;
    }
    if (isA<emptyPolyPatch>(pp))
    {
        return curvatureFlags::section2D;
    }
    if (isA<wedgePolyPatch>(pp))
    {
        return curvatureFlags::axisymmetric;
    }
    return 0;
}


//- The unit normal of a planar patch over all processors; an empty patch
//  (front and back in one) by the magnitudes of the components, as
//  polyMesh finds the empty direction
static vector planeNormal(const polyPatch& pp)
{
    vector n =
        isA<emptyPolyPatch>(pp)
      ? gSum(cmptMag(pp.faceAreas()))
      : gSum(pp.faceAreas());
    const scalar magN = mag(n);
    return magN > VSMALL ? n/magN : vector::zero;
}


//- The faces of a patch that have none of the wall's points (every face
//  where wall is null, or where no processor has such a face): a moved
//  wall point moves the planes' averages only through the faces it is a
//  point of
static boolList facesOffTheWall(const polyPatch& pp, const labelHashSet* wall)
{
    // A size the compiler sees non-negative (no -Walloc-size-larger-than)
    boolList kept(max(pp.size(), label(0)), true);
    if (!wall)
    {
        return kept;
    }
    bool any = false;
    forAll(pp, facei)
    {
        for (const label pointi : pp[facei])
        {
            if (wall->found(pointi))
            {
                kept[facei] = false;
                break;
            }
        }
        any = any || kept[facei];
    }
    if (!returnReduce(any, orOp<bool>()))
    {
        kept = true;
    }
    return kept;
}


//- The axis where two wedge planes of the mesh meet, its unit direction
//  and a point, from the planes' faces off the wall (every face without
//  one); false (and both left as they are) where there is none
//  (collective)
static bool findAxis
(
    const polyBoundaryMesh& pbm,
    vector& axis,
    point& axisPoint,
    const labelHashSet* wall = nullptr
)
{
    // The first wedge plane and the one that makes the largest angle with
    // it, each its faces' normal and mean offset
    label first = -1;
    label second = -1;
    scalar largest = 0;
    vectorField normals(pbm.size(), Zero);
    scalarField offsets(pbm.size(), Zero);
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        if (!isA<wedgePolyPatch>(pp))
        {
            continue;
        }
        // (summed in the order of gSum and gAverage: every face kept is
        // their sum to the bit)
        const boolList kept(facesOffTheWall(pp, wall));
        vector n(Zero);
        forAll(pp, facei)
        {
            if (kept[facei])
            {
                n += pp.faceAreas()[facei];
            }
        }
        reduce(n, sumOp<vector>());
        normals[patchi] = mag(n) > VSMALL ? n/mag(n) : vector::zero;
        scalar sum = 0;
        label count = 0;
        forAll(pp, facei)
        {
            if (kept[facei])
            {
                sum += pp.faceCentres()[facei] & normals[patchi];
                ++count;
            }
        }
        offsets[patchi] =
            returnReduce(sum, sumOp<scalar>())
           /max(returnReduce(count, sumOp<label>()), label(1));
        if (first < 0)
        {
            first = patchi;
        }
        else if (mag(normals[first] ^ normals[patchi]) > largest)
        {
            largest = mag(normals[first] ^ normals[patchi]);
            second = patchi;
        }
    }
    if (!(second >= 0 && largest > 1e-8))
    {
        return false;
    }

    const vector& n1 = normals[first];
    const vector& n2 = normals[second];
    const scalar d1 = offsets[first];
    const scalar d2 = offsets[second];

    // The line where the planes n1.x = d1 and n2.x = d2 meet
    axis = (n1 ^ n2)/largest;
    axisPoint = (d1*(n2 ^ axis) - d2*(n1 ^ axis))/largest;
    return true;
}

} // End namespace Foam


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::edgeCompletion::edgeCompletion()
:
    hasSections_(false),
    wallFreeAxis_(Zero),
    wallFreeAxisPoint_(Zero)
{}


Foam::edgeCompletion::edgeCompletion
(
    const labelList& kinds,
    const List<vectorList>& planes,
    const tensorField& rotations,
    const labelList& mirrorPoints,
    const vectorField& mirrorNormals,
    const vector& axis,
    const point& axisPoint
)
:
    sections_
    (
        labelList(kinds),
        List<vectorList>(planes),
        tensorField(rotations),
        mag(axis) > 0 ? axis/mag(axis) : axis,
        axisPoint
    ),
    mirrorPoints_(mirrorPoints),
    mirrorNormals_(mirrorNormals),
    hasSections_(false),
    wallFreeAxis_(Zero),
    wallFreeAxisPoint_(Zero)
{
    for (const label kind : kinds)
    {
        hasSections_ = hasSections_ || (kind & curvatureFlags::section);
    }
}


Foam::edgeCompletion::edgeCompletion
(
    const patchPointSynchroniser& synchroniser,
    const labelUList& patchIDs,
    const faceList& faces,
    const edgeList& edges
)
:
    edgeCompletion()
{
    const polyMesh& mesh = synchroniser.mesh();
    const labelList& meshPoints = synchroniser.meshPoints();
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();

    const labelHashSet selected(patchIDs);

    vector axis(Zero);
    point axisPoint(Zero);
    const bool hasAxis = findAxis(pbm, axis, axisPoint);
    if (hasAxis)
    {
        const labelHashSet wall(meshPoints);
        findAxis(pbm, wallFreeAxis_, wallFreeAxisPoint_, &wall);
    }

    labelList roles(pbm.size(), Zero);
    vectorField normals(pbm.size(), Zero);
    bool any = false;
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        if (selected.found(patchi) || isA<processorPolyPatch>(pp))
        {
            continue;
        }
        roles[patchi] = patchRole(pp);
        if (roles[patchi] == curvatureFlags::axisymmetric && !hasAxis)
        {
            // A single wedge plane: nothing to revolve about
            roles[patchi] = 0;
        }
        if (roles[patchi] && !isA<symmetryPolyPatch>(pp))
        {
            normals[patchi] = planeNormal(pp);
        }
        any = any || roles[patchi];
        hasSections_ = hasSections_ || (roles[patchi] & curvatureFlags::section);
    }
    if (!any)
    {
        return;
    }

    // Addressing of the surface only (no whole-mesh lists): its points by
    // mesh point, its edges by their local points
    const label nPoints = meshPoints.size();
    Map<label> localPoint(2*nPoints);
    forAll(meshPoints, pointi)
    {
        localPoint.insert(meshPoints[pointi], pointi);
    }
    EdgeMap<label> localEdge(2*edges.size());
    forAll(edges, edgei)
    {
        localEdge.insert(edges[edgei], edgei);
    }

    // Another processor may hold a face of such a patch at a surface edge
    // where it has no surface face: the edge is then on the coupled patch,
    // where the surface's points are marked for every processor
    const globalMeshData& gd = mesh.globalData();
    const indirectPrimitivePatch& cpp = gd.coupledPatch();
    const Map<label>& cppPoint = cpp.meshPointMap();
    labelList cppOnSurface(cpp.nPoints(), Zero);
    forAll(meshPoints, pointi)
    {
        const auto iter = cppPoint.cfind(meshPoints[pointi]);
        if (iter.found())
        {
            cppOnSurface[*iter] = 1;
        }
    }
    globalMeshData::syncData
    (
        cppOnSurface,
        gd.globalPointSlaves(),
        gd.globalPointTransformedSlaves(),
        gd.globalPointSlavesMap(),
        maxEqOp<label>()
    );

    // The patch of each surface edge on such a patch (the largest index
    // where there are two), and of each coupled-patch edge
    labelList edgePatch(edges.size(), -1);
    labelList cppEdgePatch(cpp.nEdges(), -1);
    forAll(pbm, patchi)
    {
        if (!roles[patchi])
        {
            continue;
        }
        for (const face& f : pbm[patchi])
        {
            forAll(f, fp)
            {
                const label a = f[fp];
                const label b = f.nextLabel(fp);
                const auto localA = localPoint.cfind(a);
                const auto localB = localPoint.cfind(b);
                if (localA.found() && localB.found())
                {
                    const auto edgeIter =
                        localEdge.cfind(edge(*localA, *localB));
                    if (edgeIter.found())
                    {
                        edgePatch[*edgeIter] =
                            max(edgePatch[*edgeIter], patchi);
                    }
                }
                const auto cppA = cppPoint.cfind(a);
                const auto cppB = cppPoint.cfind(b);
                if
                (
                    cppA.found() && cppB.found()
                 && cppOnSurface[*cppA] && cppOnSurface[*cppB]
                )
                {
                    for (const label cppEdgei : cpp.pointEdges()[*cppA])
                    {
                        if (cpp.edges()[cppEdgei].otherVertex(*cppA) == *cppB)
                        {
                            cppEdgePatch[cppEdgei] =
                                max(cppEdgePatch[cppEdgei], patchi);
                        }
                    }
                }
            }
        }
    }
    globalMeshData::syncData
    (
        cppEdgePatch,
        gd.globalEdgeSlaves(),
        gd.globalEdgeTransformedSlaves(),
        gd.globalEdgeSlavesMap(),
        maxEqOp<label>()
    );
    const labelList& cppEdgeOf = synchroniser.coupledPatchEdges();
    forAll(synchroniser.coupledEdges(), i)
    {
        label& patchi = edgePatch[synchroniser.coupledEdges()[i]];
        patchi = max(patchi, cppEdgePatch[cppEdgeOf[i]]);
    }

    // The (up to two) patches of each point, from its edges on them
    labelList lowPatch(nPoints, labelMax);
    labelList highPatch(nPoints, -1);
    EdgeMap<label> sectionEdgeIndex;
    forAll(edges, edgei)
    {
        const label patchi = edgePatch[edgei];
        if (patchi < 0)
        {
            continue;
        }
        // A section edge once over its copies: a baffle's, on the faces
        // of both its sides, has one on each side's processor where the
        // sides are decomposed apart
        if
        (
            roles[patchi] != curvatureFlags::symmetry
         && synchroniser.countsEdge(edgei)
        )
        {
            sectionEdgeIndex.insert(edges[edgei], sectionEdgeIndex.size());
        }
        for (const label pointi : {edges[edgei].first(), edges[edgei].second()})
        {
            lowPatch[pointi] = min(lowPatch[pointi], patchi);
            highPatch[pointi] = max(highPatch[pointi], patchi);
        }
    }
    // A section edge is on one face, which runs along it in the direction
    // of the section curve's (the surface's boundary) orientation
    sectionEdges_.setSize(sectionEdgeIndex.size());
    for (const face& f : faces)
    {
        forAll(f, fp)
        {
            const edge e(f[fp], f.nextLabel(fp));
            const auto iter = sectionEdgeIndex.cfind(e);
            if (iter.found())
            {
                sectionEdges_[*iter] = e;
            }
        }
    }

    synchroniser.combineCopies(lowPatch, minEqOp<label>(), labelMax);
    synchroniser.combineCopies(highPatch, maxEqOp<label>(), label(-1));

    // Normals of curved symmetry patches at their points, over processors
    vectorField lowNormal(nPoints, Zero);
    vectorField highNormal(nPoints, Zero);
    const vectorField& faceAreas = mesh.faceAreas();
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        if (!roles[patchi] || !isA<symmetryPolyPatch>(pp))
        {
            continue;
        }
        forAll(pp, i)
        {
            for (const label meshPointi : pp[i])
            {
                const auto iter = localPoint.cfind(meshPointi);
                if (!iter.found())
                {
                    continue;
                }
                const label pointi = *iter;
                if (lowPatch[pointi] == patchi)
                {
                    lowNormal[pointi] += faceAreas[pp.start() + i];
                }
                if (highPatch[pointi] == patchi)
                {
                    highNormal[pointi] += faceAreas[pp.start() + i];
                }
            }
        }
    }
    fieldBundle planeNormals;
    synchroniser.sumCopies(planeNormals.add(lowNormal).add(highNormal));

    labelList kinds(nPoints, Zero);
    List<vectorList> planes(nPoints);
    tensorField rotations;
    bitSet unresolved(nPoints);
    DynamicList<label> mirrorPoints;
    DynamicList<vector> mirrorNormals;
    for (label pointi = 0; pointi < nPoints; ++pointi)
    {
        const label slots[2] = {lowPatch[pointi], highPatch[pointi]};
        const vector slotNormals[2] = {lowNormal[pointi], highNormal[pointi]};
        for (label sloti = 0; sloti < 2; ++sloti)
        {
            const label patchi = slots[sloti];
            if
            (
                patchi < 0 || patchi == labelMax
             || (sloti == 1 && patchi == slots[0])
            )
            {
                continue;
            }
            vector m =
                isA<symmetryPolyPatch>(pbm[patchi])
              ? slotNormals[sloti]
              : normals[patchi];
            const scalar magM = mag(m);
            if (!(magM > VSMALL))
            {
                // A curved symmetry patch without a face here
                unresolved.set(pointi);
                continue;
            }
            m /= magM;

            if
            (
                roles[patchi] == curvatureFlags::axisymmetric
             && !(kinds[pointi] & curvatureFlags::axisymmetric)
            )
            {
                if (rotations.empty())
                {
                    rotations.setSize(nPoints, tensor::I);
                }
                rotations[pointi] =
                    refCast<const wedgePolyPatch>(pbm[patchi]).faceT();
            }
            kinds[pointi] |= roles[patchi];
            planes[pointi].append(m);
            if (roles[patchi] == curvatureFlags::symmetry)
            {
                mirrorPoints.append(pointi);
                mirrorNormals.append(m);
            }
        }
    }
    mirrorPoints_.transfer(mirrorPoints);
    mirrorNormals_.transfer(mirrorNormals);
    sections_ = sectionPlanes
    (
        std::move(kinds), std::move(planes), std::move(rotations), axis,
        axisPoint
    );

    DynamicList<label> closedEdges;
    forAll(edges, edgei)
    {
        const edge& e = edges[edgei];
        const label patchi = edgePatch[edgei];
        if
        (
            patchi >= 0
         && !(
                roles[patchi] == curvatureFlags::symmetry
             && (unresolved.test(e.first()) || unresolved.test(e.second()))
            )
        )
        {
            closedEdges.append(edgei);
        }
    }
    closedEdges_.transfer(closedEdges);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::edgeCompletion::axisMoved
(
    const polyMesh& mesh,
    const labelUList& wallPoints
) const
{
    if (!(mag(wallFreeAxis_) > 0))
    {
        return false;
    }
    // From the planes' faces off the wall, as when built: a moved wall
    // point (a design step, a finite difference) is no moved axis, whose
    // derivative the adjoint does not have
    const labelHashSet wall(wallPoints);
    vector now(Zero);
    point nowPoint(Zero);
    if (!findAxis(mesh.boundaryMesh(), now, nowPoint, &wall))
    {
        return true;
    }
    // Round-off of the mesh's extent: the same on every processor (the
    // bounds and the axis are over all of them)
    const scalar tolerance = 1e-10*mag(mesh.bounds().span());
    const vector offset = nowPoint - wallFreeAxisPoint_;
    return
        mag(now ^ wallFreeAxis_) > 1e-10
     || mag(offset - (offset & wallFreeAxis_)*wallFreeAxis_) > tolerance;
}


void Foam::edgeCompletion::mirror(scalarField& values) const
{
    for (const label pointi : mirrorPoints_)
    {
        values[pointi] *= 2;
    }
}


void Foam::edgeCompletion::mirror(vectorField& values) const
{
    forAll(mirrorPoints_, i)
    {
        const vector& m = mirrorNormals_[i];
        vector& v = values[mirrorPoints_[i]];

        // v + (I - 2 m m) v
        v = 2*(v - (v & m)*m);
    }
}


// ************************************************************************* //
