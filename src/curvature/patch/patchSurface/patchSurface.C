/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "patchSurface.H"
#include "indirectPrimitivePatch.H"
#include "wallPolyPatch.H"
#include "processorPolyPatch.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::patchSurface::patchSurface
(
    const polyMesh& mesh,
    const labelList& patchIDs,
    const surfaceTopology::polygonTreatment polygons
)
:
    mesh_(mesh),
    patchIDs_(patchIDs)
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

    DynamicList<label> faceLabels;
    for (const label patchi : patchIDs_)
    {
        const polyPatch& pp = pbm[patchi];
        forAll(pp, i)
        {
            faceLabels.append(pp.start() + i);
        }
    }
    faceLabels_.transfer(faceLabels);

    const indirectPrimitivePatch surface
    (
        IndirectList<face>(mesh_.faces(), faceLabels_),
        mesh_.points()
    );

    topology_.reset
    (
        new surfaceTopology
        (
            surface.localFaces(), surface.nPoints(), polygons
        )
    );
    synchroniser_.reset
    (
        new patchPointSynchroniser(mesh_, surface.meshPoints(), patchIDs_)
    );
    synchroniser_->syncTopology(*topology_);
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
                << " selects no patch" << nl
                << "Valid patch names: " << flatOutput(pbm.names()) << nl
                << "Valid patch groups: "
                << flatOutput(pbm.groupPatchIDs().sortedToc()) << nl
                << exit(FatalIOError);
        }
        for (const wordRe& patchName : patchNames)
        {
            const labelHashSet matched
            (
                pbm.patchSet(wordRes(one(), patchName), false, true)
            );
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
                    << nl << "Valid patch names: "
                    << flatOutput(pbm.names()) << nl
                    << "Valid patch groups: "
                    << flatOutput(pbm.groupPatchIDs().sortedToc()) << nl
                    << exit(FatalIOError);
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
                << " patches entry" << nl << "Valid patch names: "
                << flatOutput(pbm.names()) << nl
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
        wordList names(patchIDs.size());
        forAll(patchIDs, i)
        {
            names[i] = pbm[patchIDs[i]].name();
        }
        FatalIOErrorInFunction(dict)
            << "The patches selected by " << owner.c_str()
            << ' ' << flatOutput(names) << " have no face" << nl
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

Foam::tmp<Foam::pointField> Foam::patchSurface::points() const
{
    return tmp<pointField>::New(mesh_.points(), meshPoints());
}

// ************************************************************************* //
