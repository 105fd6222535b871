/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureSurface.H"
#include "curvatureFlags.H"
#include "SubList.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureSurface::curvatureSurface
(
    const UList<face>& faces,
    const label nPoints,
    const surfaceTopology::polygonTreatment polygons
)
:
    topology_(new surfaceTopology(faces, nPoints, polygons)),
    synchroniser_(new pointSynchroniser(nPoints)),
    numbering_(new surfacePointNumbering(nPoints)),
    completion_(),
    faceGroupStarts_({0, faces.size()})
{
    flagMultipleFans();
}


Foam::curvatureSurface::curvatureSurface
(
    const UList<face>& faces,
    const pointField& points,
    const surfaceTopology::polygonTreatment polygons
)
:
    curvatureSurface(faces, points.size(), polygons)
{
    findHangingNodes(points);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::curvatureSurface::hasBoundary() const
{
    if (hasBoundary_ < 0)
    {
        bool any = false;
        for (const label flags : topology_->pointFlags())
        {
            any = any || (flags & curvatureFlags::boundary);
        }
        hasBoundary_ = returnReduce(any, orOp<bool>());
    }
    return hasBoundary_;
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::curvatureSurface::findHangingNodes(const pointField& points)
{
    const surfacePointNumbering& numbering = *numbering_;
    boolList allowed(points.size());
    forAll(allowed, pointi)
    {
        allowed[pointi] = !numbering.shared(pointi);
    }
    const hangingNodes nodes(topology_->faces(), points, allowed);

    // The nodes left alone, each counted once over its copies, by cause:
    // a point shared with another processor is never treated (its faces
    // are not all here); the others are where the faces do not merge
    const label onProcessorBoundary = 1;
    const label notMergeable = 2;
    labelList rejected(points.size(), Zero);
    for (const label pointi : nodes.rejected())
    {
        rejected[pointi] = allowed[pointi] ? notMergeable : onProcessorBoundary;
    }
    synchroniser_->combineFlags(rejected);
    const boolList& counted = synchroniser_->counted();
    label nRejected[2] = {0, 0};
    forAll(rejected, pointi)
    {
        if (counted[pointi] && rejected[pointi])
        {
            ++nRejected[(rejected[pointi] & notMergeable) ? 1 : 0];
        }
    }
    reduce(nRejected[0], sumOp<label>());
    reduce(nRejected[1], sumOp<label>());
    if (nRejected[0])
    {
        WarningInFunction
            << nRejected[0] << " collinear hanging node(s) on a processor"
            << " boundary left regular points of their faces (their values"
            << " are not those of the conforming mesh; a decomposition that"
            << " keeps each refined face on one processor treats them)"
            << endl;
    }
    if (nRejected[1])
    {
        WarningInFunction
            << nRejected[1] << " collinear hanging node(s) left regular"
            << " points of their faces: their faces do not merge into one"
            << " convex polygon (their values are not those of the"
            << " conforming mesh)" << endl;
    }

    if (!nodes.empty())
    {
        topology_->setHangingNodes(nodes);
    }
}


void Foam::curvatureSurface::flagMultipleFans()
{
    const surfacePointNumbering& numbering = *numbering_;
    const labelList& globalIds = numbering.globalIds();
    const label nPoints = globalIds.size();

    labelList starts;
    List<labelPair> corners;
    topology_->pointLinks(starts, corners);
    const auto link = [&](const label pointi)
    {
        return SubList<labelPair>
        (
            corners, starts[pointi + 1] - starts[pointi], starts[pointi]
        );
    };

    // A point with all its faces here: its link is here
    labelList flags(nPoints, Zero);
    DynamicList<label> neighbours(32);
    DynamicList<label> parent(32);
    bool anyShared = false;
    for (label pointi = 0; pointi < nPoints; ++pointi)
    {
        if (numbering.shared(pointi))
        {
            anyShared = true;
        }
        else if (surfaceTopology::nFans(link(pointi), neighbours, parent) > 1)
        {
            flags[pointi] = curvatureFlags::nonManifold;
        }
    }

    // A point with copies elsewhere has its faces on several processors:
    // its link is assembled at its owner, in global numbers
    if (anyShared || Pstream::parRun())
    {
        List<labelPairList> sharedLinks(nPoints);
        for (label pointi = 0; pointi < nPoints; ++pointi)
        {
            if (numbering.shared(pointi))
            {
                labelPairList& shared = sharedLinks[pointi];
                shared = link(pointi);
                for (labelPair& corner : shared)
                {
                    corner = labelPair
                    (
                        globalIds[corner.first()], globalIds[corner.second()]
                    );
                }
            }
        }
        const List<labelPairList> ownedLinks
        (
            numbering.gatherAtOwners(sharedLinks)
        );
        const labelList& ownedPoints = numbering.ownedPoints();
        forAll(ownedPoints, i)
        {
            if
            (
                numbering.shared(ownedPoints[i])
             && surfaceTopology::nFans(ownedLinks[i]) > 1
            )
            {
                flags[ownedPoints[i]] = curvatureFlags::nonManifold;
            }
        }
    }
    synchroniser_->combineFlags(flags);

    boolList multipleFans(nPoints);
    forAll(flags, pointi)
    {
        multipleFans[pointi] = flags[pointi];
    }
    topology_->setMultipleFans(multipleFans);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::curvatureSurface::completeRingSums(fieldBundle& fields) const
{
    synchroniser_->sumCopies(fields);
    for (scalarField& values : fields.scalars)
    {
        completion_.mirror(values);
    }
    for (vectorField& values : fields.vectors)
    {
        completion_.mirror(values);
    }
}


const Foam::surfaceNeighbourhoods& Foam::curvatureSurface::neighbourhoods
(
    const label nRings,
    const pointField& points
) const
{
    if (nRings >= neighbourhoods_.size())
    {
        neighbourhoods_.setSize(nRings + 1);
    }
    if (!neighbourhoods_.set(nRings))
    {
        neighbourhoods_.set
        (
            nRings,
            new surfaceNeighbourhoods
            (
                *topology_, *numbering_, *synchroniser_, completion_,
                nRings, points
            )
        );
    }
    return neighbourhoods_[nRings];
}

// ************************************************************************* //
