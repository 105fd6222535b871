/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureOptions.H"
#include "areaScheme.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::curvatureOptions::addOptions()
{
    string schemes;
    for (const word& name : areaScheme::names())
    {
        schemes += ' ' + name;
    }
    argList::addOption
    (
        "scheme",
        "name",
        "Area scheme:" + schemes + " (default SGAC)"
    );
    argList::addOption("p", "value", "p-norm exponent > 0 (default 3)");
    argList::addOption
    (
        "aggregate",
        "faces|points",
        "What the p-norm runs over (default faces)"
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
    for (const word& option : {"scheme", "aggregate"})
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
