/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureOptions.H"
#include "areaScheme.H"
#include "surfaceTopology.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

// The choices as the option's help lists them
Foam::string choices(const Foam::wordList& names)
{
    Foam::string result;
    for (const Foam::word& name : names)
    {
        result += ' ' + name;
    }
    return result;
}

} // End anonymous namespace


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
        "scheme",
        "name",
        "Area scheme:" + choices(areaScheme::names()) + " (default SGAC)"
    );
    argList::addOption("p", "value", "p-norm exponent > 0 (default 3)");
    argList::addOption
    (
        "aggregate",
        "faces|points",
        "What the p-norm runs over (default faces)"
    );
    argList::addOption
    (
        "polygons",
        "name",
        "How polygons become triangles:"
      + choices(surfaceTopology::polygonTreatmentNames.toc())
      + " (default " + defaultPolygons + ')' 
    );
    argList::addBoolOption
    (
        "includeBoundary",
        "Boundary points enter the constraint value"
    );
}


void Foam::curvatureOptions::addEntries
(
    const argList& args,
    dictionary& dict
)
{
    for (const char* option : {"scheme", "aggregate", "polygons"})
    {
        if (args.found(option))
        {
            dict.add(option, args.get<word>(option));
        }
    }
    if (args.found("p"))
    {
        dict.add("p", args.get<scalar>("p"));
    }
    dict.add("includeBoundary", args.found("includeBoundary"));
}

// ************************************************************************* //
