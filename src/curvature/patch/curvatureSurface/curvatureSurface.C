/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureSurface.H"
#include "curvatureFlags.H"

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


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::curvatureSurface::flagMultipleFans()
{
    // The link of each point in global numbers, assembled at its owner
    const labelList& globalIds = numbering_->globalIds();
    List<labelPairList> links(topology_->pointLinks());
    for (labelPairList& link : links)
    {
        for (labelPair& corner : link)
        {
            corner = labelPair
            (
                globalIds[corner.first()], globalIds[corner.second()]
            );
        }
    }
    const List<labelPairList> ownedLinks(numbering_->gatherAtOwners(links));

    labelList flags(topology_->nPoints(), Zero);
    const labelList& ownedPoints = numbering_->ownedPoints();
    forAll(ownedPoints, i)
    {
        if (surfaceTopology::nFans(ownedLinks[i]) > 1)
        {
            flags[ownedPoints[i]] = curvatureFlags::nonManifold;
        }
    }
    synchroniser_->combineFlags(flags);

    boolList multipleFans(flags.size());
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
