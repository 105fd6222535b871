/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "featureEdgeDistance.H"
#include "treeBoundBox.H"
#include "Random.H"
#include "ListOps.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::featureEdgeDistance::buildTree()
{
    if (edges_.empty())
    {
        return;
    }

    // As snappyHexMesh's refinementFeatures: the points' box, extended a
    // little and off-centre so that symmetric geometry does not put edges
    // on the octree's cell faces (a fixed seed: the same tree every run)
    Random rndGen(65431);
    treeBoundBox bb(treeBoundBox(points_).extend(rndGen, 1e-4));
    bb.min() -= point::uniform(ROOTVSMALL);
    bb.max() += point::uniform(ROOTVSMALL);

    tree_.reset
    (
        new indexedOctree<treeDataEdge>
        (
            treeDataEdge(false, edges_, points_, identity(edges_.size())),
            bb,
            8,      // maxLevel
            10,     // leafSize
            3.0     // duplicity
        )
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::featureEdgeDistance::featureEdgeDistance(const edgeMesh& features)
:
    points_(features.points()),
    edges_(features.edges())
{
    buildTree();
}


Foam::featureEdgeDistance::featureEdgeDistance(const UList<fileName>& files)
{
    DynamicList<point> points;
    DynamicList<edge> edges;
    for (const fileName& file : files)
    {
        if (!isFile(file))
        {
            FatalErrorInFunction
                << "No feature edge file " << file << nl
                << "(surfaceFeatureExtract writes <surface>.eMesh to "
                << "constant/triSurface)" << exit(FatalError);
        }
        const edgeMesh features(file);
        const label offset = points.size();
        points.append(features.points());
        for (const edge& e : features.edges())
        {
            edges.append(edge(e[0] + offset, e[1] + offset));
        }
    }
    points_.transfer(points);
    edges_.transfer(edges);
    buildTree();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalarField Foam::featureEdgeDistance::distances
(
    const pointField& points,
    const scalar maxDistance
) const
{
    scalarField result(points.size(), GREAT);
    if (!tree_.valid() || !(maxDistance >= 0))
    {
        return result;
    }
    const scalar searchSqr = sqr(maxDistance) + ROOTVSMALL;
    forAll(points, pointi)
    {
        const pointIndexHit hit(tree_->findNearest(points[pointi], searchSqr));
        if (hit.hit())
        {
            result[pointi] = mag(hit.hitPoint() - points[pointi]);
        }
    }
    return result;
}


Foam::boolList Foam::featureEdgeDistance::within
(
    const pointField& points,
    const scalarField& tolerance
) const
{
    boolList result(points.size(), false);
    if (!tree_.valid())
    {
        return result;
    }
    forAll(points, pointi)
    {
        const scalar d = tolerance[pointi];
        if (d > 0)
        {
            // The tree finds what is strictly nearer than its radius: a
            // point at exactly the tolerance is within it
            const pointIndexHit hit
            (
                tree_->findNearest(points[pointi], 2*sqr(d))
            );
            result[pointi] =
                hit.hit() && magSqr(hit.hitPoint() - points[pointi]) <= sqr(d);
        }
    }
    return result;
}


Foam::boolList Foam::featureEdgeDistance::within
(
    const pointField& points,
    const scalar tolerance
) const
{
    return within(points, scalarField(points.size(), tolerance));
}

// ************************************************************************* //
