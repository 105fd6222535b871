/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureOptions.H"
#include "curvatureAggregate.H"
#include "IStringStream.H"
#include "areaScheme.H"
#include "cotangent.H"
#include "curvatureConstraint.H"
#include "curvatureQuantity.H"
#include "surfaceTopology.H"
#include "stringOps.H"
#include "fileNameList.H"

#include <cmath>
#include <cstdlib>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- The words separated by spaces, for option help
static string spaced(const UList<word>& words)
{
    string result;
    for (const word& w : words)
    {
        result += (result.empty() ? "" : " ") + w;
    }
    return result;
}


//- A number option's value, as argList reads it, but an error for a text
//  that spells a value that is not finite (nan, inf): v1912's readDouble
//  stops on it with a floating-point exception where OpenFOAM traps them
static scalar finiteOption(const argList& args, const word& option)
{
    const string& text = args[option];
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end != text.c_str() && !std::isfinite(value))
    {
        FatalErrorInFunction
            << "-" << option << " " << text << ": not a finite number"
            << exit(FatalError);
    }
    return args.get<scalar>(option);
}

} // End namespace Foam


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::curvatureOptions::addOptions()
{
    const word defaultPolygons
    (
        surfaceTopology::polygonTreatmentNames
        [
            surfaceTopology::defaultPolygons
        ]
    );
    argList::addOption
    (
        "estimator",
        "name",
        "Curvature estimator: " + spaced(curvatureEstimator::names())
      + " (default " + curvatureEstimator::defaultName
      + "; -scheme selects cotangent)"
    );
    argList::addOption
    (
        "estimatorCoeffs",
        "dict",
        "The estimator's coefficients, as <estimator>Coeffs in a dictionary,"
        " e.g. -estimatorCoeffs '{rings 2; degree 4;}' for fitted"
    );
    argList::addOption
    (
        "scheme",
        "name",
        "Area scheme of the cotangent estimator, which it selects: "
      + spaced(areaScheme::names())
      + " (default " + curvatureEstimators::cotangent::defaultScheme + ')'
    );
    argList::addOption
    (
        "p",
        "value",
        "Exponent > 0 of the mean, pointMean, faces and points aggregates"
        " (default 3)"
    );
    argList::addOption
    (
        "aggregate",
        "name",
        "The constraint value: " + spaced(curvatureAggregate::names())
      + " (default " + curvatureAggregate::defaultType + ')'
    );
    argList::addOption("rho", "value", "Sharpness of the KS aggregate");
    argList::addOption
    (
        "polygons",
        "name",
        "How polygons become triangles: "
      + spaced(surfaceTopology::polygonTreatmentNames.toc())
      + " (default " + defaultPolygons + ')'
    );
    argList::addBoolOption
    (
        "excludeBoundary",
        "Points on the surface's edge (one-sided estimates) stay out of the"
        " constraint value"
    );
    argList::addBoolOption
    (
        "excludeFeatures",
        "Points on sharp edges stay out of the constraint value"
    );
    argList::addOption
    (
        "featureAngle",
        "degrees",
        "Crease angle that flags a point as on a sharp edge (default "
      + Foam::name(curvatureFeatures::defaultFeatureAngle) + ')'
    );
    argList::addOption
    (
        "features",
        "list",
        "Feature points from the geometry's edges instead of -featureAngle:"
        " .eMesh files, e.g. '(motorBike.eMesh)' (relative names in"
        " constant/triSurface of the case, else in the working directory)"
    );
    argList::addOption
    (
        "featureDistance",
        "fraction",
        "With -features: the tolerance, a fraction of the point's mean edge"
        " length (default "
      + Foam::name(curvatureFeatures::defaultFeatureDistance) + ')'
    );
    argList::addOption
    (
        "minRadius",
        "r",
        "The physical bound: no radius of curvature below r, kappa_max ="
        " 1/r^2 (the bound, the margin C - b, and the faces and points"
        " above it: aboveLimit, pointAboveLimit)"
    );
    argList::addOption
    (
        "maxTotalCurvature",
        "kappa",
        "The physical bound kappa_max of the total curvature (instead of"
        " -minRadius)"
    );
    argList::addBoolOption
    (
        "sensitivities",
        "Also dC/dx of the constraint value (the reverse sweep):"
        " pointSensitivity, normalSensitivity"
    );

    wordList defaults;
    for (const curvatureQuantity& q : curvatureQuantity::defaults())
    {
        defaults.append(q.name);
    }
    argList::addOption
    (
        "fields",
        "list",
        "Output quantities, e.g. '(pointH pointNormal)': "
      + spaced(curvatureQuantity::names())
      + " (default " + spaced(defaults) + ')'
    );
}


void Foam::curvatureOptions::addEntries
(
    const argList& args,
    dictionary& dict
)
{
    for (const char* option : {"estimator", "scheme", "aggregate", "polygons"})
    {
        if (args.found(option))
        {
            dict.add(option, args.get<word>(option));
        }
    }
    for
    (
        const char* option
      : {
            "p", "featureAngle", "featureDistance", "rho", "minRadius",
            "maxTotalCurvature"
        }
    )
    {
        if (args.found(option))
        {
            dict.add(option, finiteOption(args, option));
        }
    }
    if (args.found("estimatorCoeffs"))
    {
        // '{rings 2; degree 4;}' or 'rings 2; degree 4;': the entries
        string text(stringOps::trim(args["estimatorCoeffs"]));
        if (text.size() > 1 && text.front() == '{' && text.back() == '}')
        {
            text = text.substr(1, text.size() - 2);
        }
        IStringStream is(text);
        const word estimator(curvatureEstimator::selectedName(dict));
        dict.add(word(estimator + "Coeffs"), dictionary(is));
    }
    if (args.found("excludeBoundary"))
    {
        dict.add("includeBoundary", Switch(false));
    }
    if (args.found("sensitivities"))
    {
        dict.add("sensitivities", Switch(true));
    }
    if (args.found("excludeFeatures"))
    {
        dict.add("excludeFeatures", Switch(true));
    }
    if (args.found("fields"))
    {
        dict.add("fields", args.getList<word>("fields"));
    }
    if (args.found("features"))
    {
        // File names with '/' need no quotes: '(a/b.eMesh c.eMesh)'
        fileNameList files;
        for
        (
            const auto& part
          : stringOps::splitAny(args["features"], "() \t\n\"")
        )
        {
            files.append(fileName(part.str()));
        }
        dict.add("features", files);
    }
}

// ************************************************************************* //
