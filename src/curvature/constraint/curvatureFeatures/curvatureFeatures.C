/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureFeatures.H"
#include "featureEdges.H"
#include "unitConversion.H"
#include "Time.H"
#include "OSspecific.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

constexpr Foam::scalar Foam::curvatureFeatures::defaultFeatureAngle;
constexpr Foam::scalar Foam::curvatureFeatures::defaultFeatureDistance;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::curvatureFeatures::readFeatures
(
    const dictionary& dict,
    const fileName& directory
)
{
    dict.readIfPresent("features", featureFiles_);
    if (featureFiles_.empty())
    {
        if (dict.found("featureDistance"))
        {
            FatalIOErrorInFunction(dict)
                << "featureDistance is the tolerance of features (edge"
                << " files), which are not given" << exit(FatalIOError);
        }
        return;
    }
    if (dict.found("featureAngle"))
    {
        FatalIOErrorInFunction(dict)
            << "Both features and featureAngle: feature points are judged"
            << " by one of them (features, the geometry's edges, replaces"
            << " the featureAngle test of the mesh)" << exit(FatalIOError);
    }
    if (!(featureDistance_ > 0) || !std::isfinite(featureDistance_))
    {
        FatalIOErrorInFunction(dict)
            << "The featureDistance " << featureDistance_ << " must be a"
            << " finite number > 0, a fraction of the mean edge length"
            << " (default " << defaultFeatureDistance << ')'
            << exit(FatalIOError);
    }

    fileNameList paths(featureFiles_.size());
    forAll(featureFiles_, i)
    {
        fileName file(featureFiles_[i]);
        file.expand();
        // A relative name: in directory, else as given (from the working
        // directory, as constant/triSurface/<name>.eMesh in a case)
        const bool relative = !file.isAbsolute() && !directory.empty();
        paths[i] =
            relative && (isFile(directory/file) || !isFile(file))
          ? directory/file : file;
        if (!isFile(paths[i]))
        {
            const fileName where(paths[i].path());
            fileNameList found;
            for (const fileName& f : readDir(where, fileName::FILE))
            {
                if (f.hasExt("eMesh"))
                {
                    found.append(f);
                }
            }
            FatalIOErrorInFunction(dict)
                << "No feature edge file " << paths[i] << " (entry features)";
            if (relative)
            {
                FatalIOError
                    << ", nor " << file << " in the working directory";
            }
            FatalIOError
                << nl << "Edge files in " << where << ": "
                << flatOutput(found) << nl
                << "(surfaceFeatureExtract writes <surface>.eMesh to"
                << " constant/triSurface)" << exit(FatalIOError);
        }
    }
    featureEdges_.reset(new featureEdgeDistance(paths));
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureFeatures::curvatureFeatures
(
    const dictionary& dict,
    const fileName& featureDirectory
)
:
    featureAngle_
    (
        dict.getOrDefault<scalar>("featureAngle", defaultFeatureAngle)
    ),
    featureDistance_
    (
        dict.getOrDefault<scalar>("featureDistance", defaultFeatureDistance)
    ),
    keepFirst_(false),
    found_(false)
{
    if (!(featureAngle_ > 0 && featureAngle_ < 180))
    {
        FatalIOErrorInFunction(dict)
            << "The featureAngle " << featureAngle_ << " must lie between 0"
            << " and 180 degrees (default " << defaultFeatureAngle
            << ", as snappyHexMesh's)" << exit(FatalIOError);
    }
    readFeatures(dict, featureDirectory);
}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::fileName Foam::curvatureFeatures::triSurfaceDirectory
(
    const Time& runTime
)
{
    return runTime.globalPath()/runTime.constant()/"triSurface";
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::string Foam::curvatureFeatures::criterion() const
{
    if (featureEdges_)
    {
        // The names unquoted: the string goes into headers and notes
        OStringStream os;
        os  << "within featureDistance " << featureDistance_
            << " of the edges of (";
        forAll(featureFiles_, i)
        {
            os  << (i ? " " : "") << featureFiles_[i].c_str();
        }
        os  << ')';
        return os.str();
    }
    return "featureAngle " + Foam::name(featureAngle_);
}


void Foam::curvatureFeatures::keepFirst
(
    const labelUList& points,
    const label nPoints
)
{
    featurePoints_.setSize(nPoints);
    featurePoints_ = false;
    for (const label pointi : points)
    {
        if (pointi < 0 || pointi >= nPoints)
        {
            FatalErrorInFunction
                << "Feature point " << pointi << " of a surface of "
                << nPoints << " points" << exit(FatalError);
        }
        featurePoints_[pointi] = true;
    }
    keepFirst_ = true;
    found_ = true;
}


void Foam::curvatureFeatures::find
(
    const curvatureSurface& surface,
    const surfaceGeometry& geometry,
    const pointField& points
)
{
    using namespace curvatureKernels;

    const surfaceTopology& topology = surface.topology();
    if
    (
        keepFirst_ && found_
     && returnReduce
        (
            featurePoints_.size() == topology.nPoints(), andOp<bool>()
        )
    )
    {
        return;
    }
    found_ = true;
    const edgeList& edges = topology.edges();
    boolList& features = featurePoints_;
    features.setSize(topology.nPoints());
    features = false;

    if (featureEdges_)
    {
        // The tolerance: a fraction of the mean length of the point's
        // edges, each edge counted once over processors
        const pointSynchroniser& synchroniser = surface.synchroniser();
        scalarField lengths(topology.nPoints(), Zero);
        scalarField nEdges(topology.nPoints(), Zero);
        forAll(edges, edgei)
        {
            if (synchroniser.countsEdge(edgei))
            {
                const edge& e = edges[edgei];
                const scalar length = e.mag(points);
                for (const label pointi : {e.first(), e.second()})
                {
                    lengths[pointi] += length;
                    nEdges[pointi] += 1;
                }
            }
        }
        fieldBundle edgeLengths;
        synchroniser.sumCopies(edgeLengths.add(lengths).add(nEdges));

        scalarField tolerance(topology.nPoints(), Zero);
        forAll(tolerance, pointi)
        {
            if (nEdges[pointi] > 0)
            {
                tolerance[pointi] =
                    featureDistance_*lengths[pointi]/nEdges[pointi];
            }
        }
        features = featureEdges_->within(points, tolerance);
        return;
    }

    // Edges shared with another processor are judged on all their faces:
    // their partial sums completed over the copies (one edge exchange)
    const pointSynchroniser& synchroniser = surface.synchroniser();
    const labelList& exchanged = synchroniser.exchangedEdges();
    const scalar angle = degToRad(featureAngle_);
    boolList feature;
    vectorField normalSums;
    scalarField faceCounts;
    featureEdges
    (
        topology, geometry, exchanged, angle, edgeStates_, feature,
        normalSums, faceCounts
    );
    fieldBundle edgeSums;
    synchroniser.sumEdgeCopies(edgeSums.add(normalSums).add(faceCounts));
    featureEdgesFinish(exchanged, angle, normalSums, faceCounts, feature);
    forAll(edges, edgei)
    {
        // Where the orientation flips the normals disagree by about 180
        // degrees: the points are misoriented, not on a crease
        if (feature[edgei] && !topology.misoriented(edgei))
        {
            features[edges[edgei].first()] = true;
            features[edges[edgei].second()] = true;
        }
    }
}

// ************************************************************************* //
