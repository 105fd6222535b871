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


void Foam::curvatureAggregates::faces::localMaxima
(
    const samples& faces,
    const samples&,
    DynamicList<scalar>& maxima
) const
{
    using namespace curvatureKernels;

    maxima.append
    (
        pNormLargest
        (
            areaNormalise(faces.values, faces.areas, faces.totalArea)(),
            faces.included
        )
    );
}


void Foam::curvatureAggregates::faces::localSums
(
    const samples& faces,
    const samples&,
    const scalarUList& maxima,
    DynamicList<scalar>& sums
) const
{
    using namespace curvatureKernels;

    sums.append
    (
        pNormSum
        (
            areaNormalise(faces.values, faces.areas, faces.totalArea)(),
            faces.included,
            p_,
            maxima[0]
        )
    );
}


Foam::scalar Foam::curvatureAggregates::faces::value
(
    const scalarUList& maxima,
    const scalarUList& sums
) const
{
    return curvatureKernels::pNormValue(maxima[0], sums[0], p_);
}


void Foam::curvatureAggregates::faces::gradient
(
    const samples& faces,
    const samples& points,
    const scalarUList&,
    const scalarUList&,
    const scalar value,
    const pointSynchroniser& synchroniser,
    adjoints& result
) const
{
    using namespace curvatureKernels;

    zeroAdjoints(faces, points, result);
    const scalarField dCdNormalised
    (
        pNormGradient
        (
            areaNormalise(faces.values, faces.areas, faces.totalArea)(),
            faces.included,
            p_,
            value
        )
    );
    // Every face area enters the total area of all processors
    scalarList throughTotal
    (
        1,
        areaNormaliseAdjoint
        (
            dCdNormalised,
            faces.values,
            faces.areas,
            faces.totalArea,
            result.faceValues,
            result.faceAreas
        )
    );
    synchroniser.sumReduce(throughTotal);
    result.faceAreas += throughTotal[0];
}

// ************************************************************************* //
