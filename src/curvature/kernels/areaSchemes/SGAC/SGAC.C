/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "SGAC.H"
#include "GAC.H"
#include "correctedVoronoi.H"
#include "addToRunTimeSelectionTable.H"
#include "curvatureEntries.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace areaSchemes
{
    defineTypeNameAndDebug(SGAC, 0);
    addToRunTimeSelectionTable(areaScheme, SGAC, dictionary);
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::areaSchemes::SGAC::SGAC(const dictionary& coeffs)
:
    areaSchemeOf<SGAC>(coeffs),
    steepness_(coeffs.getOrDefault<scalar>("steepness", 2)),
    threshold_(coeffs.getOrDefault<scalar>("threshold", 90)),
    lowerAngle_(0),
    upperAngle_(0)
{
    curvatureEntries::check
    (
        coeffs, wordList({"steepness", "threshold", "band"}), coeffs.name(),
        true
    );

    const Pair<scalar> band
    (
        coeffs.getOrDefault<Pair<scalar>>("band", Pair<scalar>(88, 92))
    );
    lowerAngle_ = band.first();
    upperAngle_ = band.second();

    if (steepness_ <= 0)
    {
        FatalIOErrorInFunction(coeffs)
            << "steepness " << steepness_ << " must be > 0"
            << exit(FatalIOError);
    }
    if (!(lowerAngle_ <= threshold_ && threshold_ <= upperAngle_))
    {
        FatalIOErrorInFunction(coeffs)
            << "band (" << lowerAngle_ << ' ' << upperAngle_
            << ") must contain threshold " << threshold_
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
Type Foam::areaSchemes::SGAC::blendWeight(const Type& angleDeg) const
{
    return 1/(1 + exp(-steepness_*(angleDeg - threshold_)));
}


// The unit tests check the sigmoid on its own
template Foam::scalar Foam::areaSchemes::SGAC::blendWeight
(
    const scalar&
) const;


template<class Type>
Foam::triple<Type> Foam::areaSchemes::SGAC::sharesOf
(
    const triangleShapeOf<Type>& shape
) const
{
    const Type theta =
        shape.angle[shape.largestAngle()]*(180/constant::mathematical::pi);

    if (theta < lowerAngle_)
    {
        return correctedVoronoi::correctedShares(shape);
    }
    if (theta > upperAngle_)
    {
        return GAC::geometryAdaptiveShares(shape);
    }

    const Type t = blendWeight(theta);
    const triple<Type> corrected(correctedVoronoi::correctedShares(shape));
    const triple<Type> adaptive(GAC::geometryAdaptiveShares(shape));

    triple<Type> share;
    for (label i = 0; i < 3; ++i)
    {
        share[i] = (1 - t)*corrected[i] + t*adaptive[i];
    }
    return share;
}



Foam::vertexShares Foam::areaSchemes::SGAC::sharesAdjoint
(
    const triangleShape& shape,
    const vertexShares& dCdShares,
    triangleShapeAdjoint& dCdShape
) const
{
    // sharesOf reversed
    const label largest = shape.largestAngle();
    const scalar degPerRad = 180/constant::mathematical::pi;
    const scalar theta = shape.angle[largest]*degPerRad;

    if (theta < lowerAngle_)
    {
        return correctedVoronoi::correctedSharesAdjoint
        (
            shape, dCdShares, dCdShape
        );
    }
    if (theta > upperAngle_)
    {
        return GAC::geometryAdaptiveSharesAdjoint(shape, dCdShares, dCdShape);
    }

    const scalar t = blendWeight(theta);
    vertexShares dCdCorrected, dCdAdaptive;
    for (label i = 0; i < 3; ++i)
    {
        dCdCorrected[i] = (1 - t)*dCdShares[i];
        dCdAdaptive[i] = t*dCdShares[i];
    }
    const vertexShares corrected
    (
        correctedVoronoi::correctedSharesAdjoint(shape, dCdCorrected, dCdShape)
    );
    const vertexShares adaptive
    (
        GAC::geometryAdaptiveSharesAdjoint(shape, dCdAdaptive, dCdShape)
    );

    vertexShares share;
    scalar dCdt = 0;
    for (label i = 0; i < 3; ++i)
    {
        share[i] = (1 - t)*corrected[i] + t*adaptive[i];
        dCdt += dCdShares[i]*(adaptive[i] - corrected[i]);
    }

    // The sigmoid's derivative, dt/dtheta = steepness t (1 - t)
    dCdShape.angle[largest] += dCdt*steepness_*t*(1 - t)*degPerRad;
    return share;
}

// ************************************************************************* //
