/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureFields.H"
#include "wordList.H"
#include "error.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::curvatureFields::resize(const label n)
{
    H.setSize(n);
    K.setSize(n);
    k1.setSize(n);
    k2.setSize(n);
    totalCurvature.setSize(n);
    normal.setSize(n);
    area.setSize(n);
    flags.setSize(n);

    H = Zero;
    K = Zero;
    k1 = Zero;
    k2 = Zero;
    totalCurvature = Zero;
    normal = Zero;
    area = Zero;
    flags = 0;
}


const Foam::wordList& Foam::curvatureFields::quantityNames()
{
    static const wordList names({"H", "K", "k1", "k2", "totalCurvature"});
    return names;
}


const Foam::scalarField& Foam::curvatureFields::quantity
(
    const word& name
) const
{
    if (name == "H") return H;
    if (name == "K") return K;
    if (name == "k1") return k1;
    if (name == "k2") return k2;
    if (name == "totalCurvature") return totalCurvature;

    FatalErrorInFunction
        << "Unknown curvature quantity " << name << nl
        << "Valid quantities: " << quantityNames()
        << exit(FatalError);

    return H;
}

// ************************************************************************* //
