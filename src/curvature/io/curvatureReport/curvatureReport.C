/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureReport.H"
#include "curvatureFlags.H"
#include "curvatureQuantity.H"
#include "IOmanip.H"
#include "OStringStream.H"
#include "Switch.H"
#include "SHA1.H"
#include <sstream>

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::string Foam::curvatureReport::fullPrecision(const scalar value)
{
    std::ostringstream os;
    os.precision(17);
    os  << value;
    return os.str();
}


Foam::string Foam::curvatureReport::shortList(const UList<word>& words)
{
    // Enough for the patches of a case; a list of 60 says nothing more
    const label maxShortList = 8;
    OStringStream os;
    os  << '(';
    forAll(words, i)
    {
        if (words.size() > maxShortList && i == maxShortList - 1)
        {
            os  << "... " << words.size() - maxShortList << " more ... "
                << words.last();
            break;
        }
        os  << (i ? " " : "") << words[i];
    }
    os  << ')';
    return os.str();
}


Foam::string Foam::curvatureReport::exclusionWarning
(
    const curvatureConstraint& constraint,
    const UList<word>& groupNames
)
{
    const curvatureInclusion& inclusion = constraint.inclusion();
    const label nPoints = inclusion.nPoints();
    const label nOut = inclusion.nExcludedPoints();

    DynamicList<word> silentGroups;
    forAll(inclusion.groupFaces(), groupi)
    {
        if
        (
            inclusion.groupFaces()[groupi]
         && !inclusion.groupIncludedFaces()[groupi]
        )
        {
            silentGroups.append(groupNames[groupi]);
        }
    }

    if
    (
        !inclusion.nAlwaysExcluded()
     && !(10*nOut > nPoints)
     && silentGroups.empty()
    )
    {
        return string::null;
    }

    OStringStream os;
    os  << nOut << " of " << nPoints << " points excluded from the"
        << " curvature constraint (flagged points:"
        << inclusion.exclusionReasons().c_str() << ").";
    const label boundaryBit = curvatureFlags::bit(curvatureFlags::boundary);
    if
    (
        inclusion.flagCounts()[boundaryBit]
     && (inclusion.excludedMask() & curvatureFlags::boundary)
    )
    {
        os  << "  Boundary points (where the surface ends on a patch that"
            << " is not symmetry, empty, wedge, cyclic or a cyclicAMI whose"
            << " sides' points coincide) enter with includeBoundary yes.";
    }
    const labelList& counts = inclusion.flagCounts();
    if (counts[curvatureFlags::bit(curvatureFlags::misoriented)])
    {
        os  << "  Misoriented points (an edge whose two faces run along it"
            << " the same way: a flipped face) have no one normal; a"
            << " surface file's faces are oriented by surfaceCurvature"
            << " -orient.";
    }
    if (counts[curvatureFlags::bit(curvatureFlags::degenerate)])
    {
        os  << "  Degenerate points touch a face of zero area or with a"
            << " point repeated (which also gives its edges one face more:"
            << " non-manifold); extrudeMesh leaves such faces on a wedge's"
            << " axis, which collapseEdges removes.";
        const string reason(constraint.estimator().noEstimateReason());
        if (!reason.empty())
        {
            os  << "  " << reason.c_str();
        }
    }
    if (counts[curvatureFlags::bit(curvatureFlags::nonManifold)])
    {
        const point& p = constraint.firstNonManifold();
        os  << "  Non-manifold points (an edge of more than two faces, or"
            << " faces in more than one fan: sheets that touch there) have"
            << " no curvature of one surface; the first (in x, y, z) is at "
            << p << '.';
    }
    if (silentGroups.size())
    {
        os  << "  No point of the patches " << flatOutput(silentGroups)
            << " enters it.";
    }
    return os.str();
}


Foam::string Foam::curvatureReport::configuration
(
    const curvatureConstraint& c,
    const UList<word>& patchNames
)
{
    // OpenFOAM reads a header's note of at most 1024 characters: a long
    // list of patches (the 63 of a snapped motorBike) is said by its
    // number, ends and digest
    OStringStream list;
    list << flatOutput(patchNames);
    string patches(list.str());
    if (patches.size() > maxPatchesLength)
    {
        OStringStream shortened;
        shortened
            << patchNames.size() << " patches (" << patchNames.first()
            << " ... " << patchNames.last() << ", SHA1 "
            << SHA1(patches).str().substr(0, 12).c_str() << ')';
        patches = shortened.str();
    }

    OStringStream os;
    os  << "patches " << patches.c_str()
        << ", " << c.estimator().description().c_str()
        << ", aggregate " << c.aggregator().description().c_str()
        << ", includeBoundary " << Switch(c.includeBoundary())
        << ", polygons "
        << surfaceTopology::polygonTreatmentNames[c.polygons()]
        << ", features " << c.featureCriterion().c_str()
        << ", excludeFeatures " << Switch(c.excludeFeatures());
    return os.str();
}


void Foam::curvatureReport::writeDatHeader
(
    const functionObjects::writeFile& file,
    Ostream& os,
    const curvatureConstraint& c,
    const polyBoundaryMesh& pbm,
    const labelUList& patchIDs
)
{
    file.writeHeader(os, "Patch curvature and the constraint value");
    file.writeHeaderValue
    (
        os, "Patches", flatOutput(patchSurface::patchNames(pbm, patchIDs))
    );
    file.writeHeaderValue
    (
        os, "patchGroups", flatOutput(patchSurface::compactNames(pbm, patchIDs))
    );
    file.writeHeaderValue(os, "estimator", c.estimator().description());
    file.writeHeaderValue(os, "aggregate", c.aggregator().description());
    file.writeHeaderValue(os, "includeBoundary", Switch(c.includeBoundary()));
    file.writeHeaderValue
    (
        os, "polygons", surfaceTopology::polygonTreatmentNames[c.polygons()]
    );
    file.writeHeaderValue(os, "features", c.featureCriterion().c_str());
    file.writeHeaderValue(os, "bound", c.bound().description());
    file.writeCommented(os, "Time");
    file.writeTabbed(os, "constraint");
    if (c.bound().given())
    {
        file.writeTabbed(os, "bound");
        file.writeTabbed(os, "margin");
    }
    if (c.bound().physical())
    {
        file.writeTabbed(os, "nFacesAboveLimit");
        file.writeTabbed(os, "nPointsAboveLimit");
    }
    for (const curvatureQuantity& q : curvatureQuantity::statisticsQuantities())
    {
        file.writeTabbed(os, "min(" + q.shortName + ')');
        file.writeTabbed(os, "max(" + q.shortName + ')');
        file.writeTabbed(os, "mean(" + q.shortName + ')');
    }
    file.writeTabbed(os, "nIncludedPoints");
    file.writeTabbed(os, "nIncludedFaces");
    for (const word& flag : curvatureFlags::names())
    {
        file.writeTabbed(os, "n(" + flag + ')');
    }
    os  << endl;
}


void Foam::curvatureReport::writeDatRow
(
    const functionObjects::writeFile& file,
    Ostream& os,
    const curvatureConstraint& c,
    const curvatureStatistics& statistics
)
{
    file.writeCurrentTime(os);
    // All the digits an optimiser or a finite difference needs
    os  << token::TAB << fullPrecision(c.value()).c_str();
    if (c.bound().given())
    {
        os  << token::TAB << fullPrecision(c.bound().value()).c_str()
            << token::TAB << fullPrecision(c.margin()).c_str();
    }
    if (c.bound().physical())
    {
        os  << token::TAB << c.nFacesAboveLimit()
            << token::TAB << c.nPointsAboveLimit();
    }
    forAll(statistics.quantities(), i)
    {
        const curvatureStatistics::minMaxMean& s = statistics[i];
        os  << token::TAB << s.min << token::TAB << s.max
            << token::TAB << s.mean;
    }
    const curvatureInclusion& inclusion = c.inclusion();
    os  << token::TAB << inclusion.nIncludedPoints()
        << token::TAB << inclusion.nIncludedFaces();
    for (const label count : inclusion.flagCounts())
    {
        os  << token::TAB << count;
    }
    os  << endl;
}


void Foam::curvatureReport::printSummary
(
    Ostream& os,
    const curvatureSurface& surface,
    const curvatureConstraint& constraint,
    const curvatureStatistics& statistics
)
{
    const surfaceTopology& topology = surface.topology();
    const curvatureInclusion& inclusion = constraint.inclusion();

    os  << "Surface: " << topology.nPoints() << " points, "
        << topology.nFaces() << " faces ("
        << topology.nTriangleFaces() << " triangles, "
        << topology.nQuadFaces() << " quadrilaterals, "
        << topology.nPolygonFaces() << " other polygons)" << nl
        << "Polygons: "
        << surfaceTopology::polygonTreatmentNames[topology.polygons()]
        << " (" << topology.weightedFaces().size() << " shape-weighted, "
        << topology.nVirtualPoints() << " with a virtual centre)" << nl
        << "Estimator: " << constraint.estimator().description().c_str() << nl
        << "Included: " << inclusion.nIncludedPoints() << " points, "
        << inclusion.nIncludedFaces() << " faces" << nl << nl;

    os  << setw(16) << "quantity" << setw(16) << "min"
        << setw(16) << "max" << setw(16) << "mean" << nl;
    forAll(statistics.quantities(), i)
    {
        const curvatureStatistics::minMaxMean& s = statistics[i];
        os  << setw(16) << statistics.quantities()[i].shortName << setw(16) << s.min
            << setw(16) << s.max << setw(16) << s.mean << nl;
    }

    os  << nl << "Constraint value ("
        << constraint.aggregator().description().c_str()
        << "): " << fullPrecision(constraint.value()).c_str() << nl;
    const curvatureBound& bound = constraint.bound();
    if (bound.given())
    {
        os  << "Bound (" << bound.description().c_str() << "): "
            << fullPrecision(bound.value()).c_str() << ", margin C - b: "
            << fullPrecision(constraint.margin()).c_str() << nl;
    }
    if (bound.physical())
    {
        os  << "Above the limit: " << constraint.nFacesAboveLimit()
            << " faces, " << constraint.nPointsAboveLimit() << " points"
            << " (largest face total curvature " << constraint.maximum()
            << ", kappa_max " << bound.limit() << ')' << nl;
    }

    const string warning
    (
        exclusionWarning(constraint, wordList(1, word("surface")))
    );
    if (!warning.empty())
    {
        os  << nl << "Warning: " << warning.c_str() << nl;
    }

    os  << nl << "Flagged points:";
    const labelList& counts = inclusion.flagCounts();
    forAll(counts, bit)
    {
        os  << ' ' << curvatureFlags::names()[bit] << ' ' << counts[bit];
    }
    os  << nl;
}

// ************************************************************************* //
