/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "faces.H"
#include "pNormAggregate.H"
#include "faceInterpolation.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureAggregates
{
    defineTypeNameAndDebug(faces, 0);
    addToRunTimeSelectionTable(curvatureAggregate, faces, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureAggregates::faces::faces(const dictionary& dict)
:
    curvatureAggregate(dict),
    p_(readExponent(dict))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::string Foam::curvatureAggregates::faces::description() const
{
    return "p-norm, p = " + Foam::name(p_) + ", over faces";
}


Foam::scalar Foam::curvatureAggregates::faces::value
(
    const samples& faces,
    const samples&
) const
{
    using namespace curvatureKernels;

    return pNorm
    (
        areaNormalise(faces.values, faces.areas, gSum(faces.areas)),
        faces.included,
        p_
    );
}


void Foam::curvatureAggregates::faces::gradient
(
    const samples& faces,
    const samples& points,
    const scalar value,
    adjoints& result
) const
{
    using namespace curvatureKernels;

    zeroAdjoints(faces, points, result);
    const scalar totalArea = gSum(faces.areas);
    const scalarField dCdNormalised
    (
        pNormGradient
        (
            areaNormalise(faces.values, faces.areas, totalArea),
            faces.included,
            p_,
            value
        )
    );
    areaNormaliseAdjoint
    (
        dCdNormalised,
        faces.values,
        faces.areas,
        totalArea,
        result.faceValues,
        result.faceAreas
    );
}

// ************************************************************************* //
