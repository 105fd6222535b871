/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "patchSurface.H"
#include "wallPolyPatch.H"
#include "processorPolyPatch.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(patchSurface, 0);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- The choices an error lists: the patches and groups but the processor
//  patches (which a selection never takes, and which differ between
//  processors) and the groups of processor patches only
static string validPatches(const polyBoundaryMesh& pbm)
{
    wordList names(pbm.nNonProcessor());
    forAll(names, patchi)
    {
        names[patchi] = pbm[patchi].name();
    }
    wordList groups;
    for (const word& group : pbm.groupPatchIDs().sortedToc())
    {
        for (const label patchi : pbm.groupPatchIDs()[group])
        {
            if (!isA<processorPolyPatch>(pbm[patchi]))
            {
                groups.append(group);
                break;
            }
        }
    }
    OStringStream os;
    os  << "Valid patch names: " << flatOutput(names) << nl
        << "Valid patch groups: " << flatOutput(groups) << nl;
    return os.str();
}

} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::patchSurface::totalTopologyCounts()
{
    const patchPointSynchroniser& synchroniser = patchSynchroniser();
    surfaceTopology& topology = *topology_;
    const edgeList& edges = topology.edges();

    // Faces on each edge, over all processors
    labelList edgeFaceCount(topology.edgeFaceCount());
    synchroniser.combineCopies(edgeFaceCount, plusEqOp<label>(), 0, true);
    for (const label edgei : completion_.closedEdges())
    {
        // The other half (mirror) or the unresolved direction (section)
        edgeFaceCount[edgei] = 2;
    }

    // A polygon's virtual centre or diagonals are neighbours of its
    // face's points on the one processor that has the face; an edge
    // counts once, at its counting copy
    const boolList& countedEdge = synchroniser.countedEdges();
    labelList valence(topology.extraNeighbours());
    forAll(edges, edgei)
    {
        if (countedEdge[edgei])
        {
            ++valence[edges[edgei].first()];
            ++valence[edges[edgei].second()];
        }
    }
    synchroniser.combineCopies(valence, plusEqOp<label>(), 0);

    // The other half (mirror) or the next layer (section) doubles the
    // neighbours off the plane
    labelList nOnPlane(topology.nPoints(), Zero);
    for (const label edgei : completion_.closedEdges())
    {
        if (countedEdge[edgei])
        {
            ++nOnPlane[edges[edgei].first()];
            ++nOnPlane[edges[edgei].second()];
        }
    }
    synchroniser.combineCopies(nOnPlane, plusEqOp<label>(), 0);
    forAll(valence, pointi)
    {
        if (completion_.kind(pointi))
        {
            valence[pointi] = 2*valence[pointi] - nOnPlane[pointi];
        }
    }

    topology.setGlobalCounts(edgeFaceCount, valence);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::patchSurface::patchSurface
(
    const polyMesh& mesh,
    const labelList& patchIDs,
    const surfaceTopology::polygonTreatment polygons
)
:
    curvatureSurface(),
    mesh_(mesh),
    patchIDs_(patchIDs)
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

    DynamicList<label> faceLabels;
    faceGroupStarts_.setSize(patchIDs_.size() + 1);
    forAll(patchIDs_, i)
    {
        faceGroupStarts_[i] = faceLabels.size();
        const polyPatch& pp = pbm[patchIDs_[i]];
        forAll(pp, facei)
        {
            faceLabels.append(pp.start() + facei);
        }
    }
    faceGroupStarts_.last() = faceLabels.size();
    faceLabels_.transfer(faceLabels);

    patch_.reset
    (
        new indirectPrimitivePatch
        (
            IndirectList<face>(mesh_.faces(), faceLabels_),
            mesh_.points()
        )
    );
    const indirectPrimitivePatch& patch = *patch_;

    topology_.reset
    (
        new surfaceTopology
        (
            patch.localFaces(),
            patch.nPoints(),
            patch.edges(),
            patch.faceEdges(),
            polygons
        )
    );

    autoPtr<patchPointSynchroniser> synchroniser
    (
        new patchPointSynchroniser(mesh_, patch.meshPoints())
    );
    synchroniser->setEdges(topology_->edges());
    synchroniser->setSeams(topology_->edges());
    completion_ = edgeCompletion
    (
        *synchroniser, patchIDs_, topology_->faces(), topology_->edges()
    );
    synchroniser_.reset(synchroniser.ptr());

    totalTopologyCounts();

    numbering_.reset(new surfacePointNumbering(patchSynchroniser()));
    flagMultipleFans();
    findHangingNodes(patch.localPoints());
}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::labelList Foam::patchSurface::selectPatches
(
    const polyBoundaryMesh& pbm,
    const dictionary& dict,
    const word& keyword,
    const string& owner,
    const string& note
)
{
    labelHashSet selected;

    wordRes patchNames;
    if (dict.readIfPresent(keyword, patchNames))
    {
        if (patchNames.empty())
        {
            FatalIOErrorInFunction(dict)
                << "The " << keyword << " entry of " << owner.c_str()
                << " selects no patch" << nl << validPatches(pbm).c_str()
                << exit(FatalIOError);
        }
        for (const wordRe& patchName : patchNames)
        {
            labelHashSet matched
            (
                pbm.patchSet(wordRes(one(), patchName), false, true)
            );
            for (const label patchi : matched.toc())
            {
                if (isA<processorPolyPatch>(pbm[patchi]))
                {
                    matched.erase(patchi);
                }
            }
            if (matched.empty())
            {
                FatalIOErrorInFunction(dict)
                    << "No patch matches " << patchName << " in the "
                    << keyword << " entry of " << owner.c_str();
                if (!note.empty())
                {
                    FatalIOError << ' ' << note.c_str();
                }
                FatalIOError
                    << nl << validPatches(pbm).c_str() << exit(FatalIOError);
            }
            selected |= matched;
        }
    }
    else
    {
        forAll(pbm, patchi)
        {
            if (isA<wallPolyPatch>(pbm[patchi]))
            {
                selected.insert(patchi);
            }
        }
        if (selected.empty())
        {
            FatalIOErrorInFunction(dict)
                << "There is no wall patch; select the patches with a"
                << " patches entry" << nl << validPatches(pbm).c_str()
                << exit(FatalIOError);
        }
    }

    // Never the processor patches
    DynamicList<label> patchIDs(selected.size());
    label nFaces = 0;
    for (const label patchi : selected.sortedToc())
    {
        if (!isA<processorPolyPatch>(pbm[patchi]))
        {
            patchIDs.append(patchi);
            nFaces += pbm[patchi].size();
        }
    }

    if (returnReduce(nFaces, sumOp<label>()) == 0)
    {
        FatalIOErrorInFunction(dict)
            << "The patches selected by " << owner.c_str()
            << ' ' << flatOutput(patchSurface::patchNames(pbm, patchIDs)) << " have no face"
            << nl
            << "Patches with faces: ";
        for (label patchi = 0; patchi < pbm.nNonProcessor(); ++patchi)
        {
            if (returnReduce(pbm[patchi].size(), sumOp<label>()))
            {
                FatalIOError << pbm[patchi].name() << ' ';
            }
        }
        FatalIOError << nl << exit(FatalIOError);
    }

    return labelList(std::move(patchIDs));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::patchSurface::fieldsArePatches
(
    const dictionary& dict,
    const wordList& quantities
)
{
    if (dict.found("patches") || !dict.found("fields"))
    {
        return false;
    }
    if (dict.found("field"))
    {
        // #includeFunc patchCurvature(wall) adds field and fields
        return true;
    }

    // #includeFunc patchCurvature(floor,bump) adds fields only: they are
    // patches unless every one is an output quantity
    for (const wordRe& name : dict.get<wordRes>("fields"))
    {
        if (name.isPattern() || !quantities.found(name))
        {
            return true;
        }
    }
    return false;
}


Foam::labelList Foam::patchSurface::selectPatches
(
    const polyBoundaryMesh& pbm,
    const dictionary& dict,
    const wordList& quantities,
    const string& owner
)
{
    const bool positional = fieldsArePatches(dict, quantities);
    if (positional)
    {
        // A word that is neither (a misspelt quantity: fields (pointH
        // pointHH)), else a quantity among patches: say which, with both
        // lists
        const wordRes names(dict.get<wordRes>("fields"));
        label neither = -1;
        label quantity = -1;
        forAll(names, i)
        {
            if (!pbm.patchSet(wordRes(one(), names[i]), false, true).empty())
            {
                continue;
            }
            if (names[i].isPattern() || !quantities.found(names[i]))
            {
                neither = i;
                break;
            }
            if (quantity < 0)
            {
                quantity = i;
            }
        }
        if (neither >= 0 || quantity >= 0)
        {
            FatalIOErrorInFunction(dict);
            if (neither >= 0)
            {
                FatalIOError
                    << names[neither] << " in the fields entry of "
                    << owner.c_str()
                    << " is neither a patch nor an output quantity";
            }
            else
            {
                FatalIOError
                    << "The fields entry of " << owner.c_str()
                    << " names patches and the quantity " << names[quantity];
            }
            FatalIOError
                << " (without a patches entry, fields names the patches, as"
                << " #includeFunc patchCurvature(floor) does, unless all"
                << " of its words are quantities)" << nl
                << validPatches(pbm).c_str()
                << "Valid quantities: " << flatOutput(quantities) << nl
                << exit(FatalIOError);
        }
    }
    return selectPatches(pbm, dict, positional ? "fields" : "patches", owner);
}


Foam::wordList Foam::patchSurface::patchNames
(
    const polyBoundaryMesh& pbm,
    const labelUList& patchIDs
)
{
    wordList names(patchIDs.size());
    forAll(patchIDs, i)
    {
        names[i] = pbm[patchIDs[i]].name();
    }
    return names;
}


Foam::wordList Foam::patchSurface::compactNames
(
    const polyBoundaryMesh& pbm,
    const labelUList& patchIDs
)
{
    const labelHashSet selected(patchIDs);

    // Groups of more than one patch, all selected, larger first
    const HashTable<labelList>& groups = pbm.groupPatchIDs();
    DynamicList<word> candidates;
    forAllConstIters(groups, iter)
    {
        label n = 0;
        bool all = true;
        for (const label patchi : iter.val())
        {
            if (!isA<processorPolyPatch>(pbm[patchi]))
            {
                ++n;
                all = all && selected.found(patchi);
            }
        }
        if (all && n > 1)
        {
            candidates.append(iter.key());
        }
    }
    Foam::sort
    (
        candidates,
        [&](const word& a, const word& b)
        {
            const label na = groups[a].size();
            const label nb = groups[b].size();
            return na > nb || (na == nb && a < b);
        }
    );

    // Each patch named once: by the first group that has it, else itself
    Map<word> nameOf(2*patchIDs.size());
    for (const word& group : candidates)
    {
        bool fresh = true;
        for (const label patchi : groups[group])
        {
            fresh = fresh && !nameOf.found(patchi);
        }
        if (!fresh)
        {
            continue;
        }
        for (const label patchi : groups[group])
        {
            nameOf.insert(patchi, group);
        }
    }
    wordList names;
    for (const label patchi : patchIDs)
    {
        const word name(nameOf.lookup(patchi, pbm[patchi].name()));
        if (!names.found(name))
        {
            names.append(name);
        }
    }
    return names;
}


Foam::wordList Foam::patchSurface::patchNames() const
{
    return patchNames(mesh_.boundaryMesh(), patchIDs_);
}


void Foam::patchSurface::reportMeshAddressing() const
{
    if (debug)
    {
        const bool built =
            returnReduce
            (
                mesh_.hasEdges() || mesh_.hasPointEdges(),
                orOp<bool>()
            );
        Info<< "patchSurface: whole-mesh edge addressing built: "
            << (built ? "yes" : "no") << endl;
    }
}


Foam::tmp<Foam::pointField> Foam::patchSurface::points() const
{
    return tmp<pointField>::New(mesh_.points(), meshPoints());
}


bool Foam::patchSurface::moved
(
    const pointField& points,
    const pointField& evaluated,
    const bool first
)
{
    return returnReduce(first || points != evaluated, orOp<bool>());
}

// ************************************************************************* //
