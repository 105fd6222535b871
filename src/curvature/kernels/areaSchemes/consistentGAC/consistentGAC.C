/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "consistentGAC.H"
#include "GAC.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace areaSchemes
{
    defineTypeNameAndDebug(consistentGAC, 0);
    addToRunTimeSelectionTable(areaScheme, consistentGAC, dictionary);
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::areaSchemes::consistentGAC::consistentGAC(const dictionary& coeffs)
:
    areaSchemeOf<consistentGAC>(coeffs),
    width_(coeffs.getOrDefault<scalar>("width", 30))
{
    const wordList valid({"width"});
    for (const entry& e : coeffs)
    {
        if (!valid.found(e.keyword()))
        {
            FatalIOErrorInFunction(coeffs)
                << "Unknown entry " << e.keyword() << " in " << coeffs.name()
                << nl << "Valid entries: " << flatOutput(valid)
                << exit(FatalIOError);
        }
    }

    if (!(width_ > 0 && width_ <= 90))
    {
        FatalIOErrorInFunction(coeffs)
            << "width " << width_ << " must be in (0, 90] degrees"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
Type Foam::areaSchemes::consistentGAC::blendWeight(const Type& angleDeg) const
{
    if (!(angleDeg > 90))
    {
        return Type(0);
    }
    if (!(angleDeg < 90 + width_))
    {
        return Type(1);
    }
    // Quintic smoothstep: t, t' and t'' continuous at both ends
    const Type s = (angleDeg - 90)/width_;
    return s*s*s*(10 + s*(6*s - 15));
}


// The unit tests check the blend on its own
template Foam::scalar Foam::areaSchemes::consistentGAC::blendWeight
(
    const scalar&
) const;


template<class Type>
Foam::triple<Type> Foam::areaSchemes::consistentGAC::sharesOf
(
    const triangleShapeOf<Type>& shape
) const
{
    const triple<Type> voronoi(voronoiShares(shape));

    const Type theta =
        shape.angle[shape.largestAngle()]*(180/constant::mathematical::pi);
    const Type t = blendWeight(theta);
    if (!(valueOf(t) > 0))
    {
        return voronoi;
    }

    // The thesis's geometry-adaptive parts, scaled to sum to 1
    const triple<Type> adaptive(GAC::geometryAdaptiveShares(shape));
    const Type adaptiveSum = adaptive[0] + adaptive[1] + adaptive[2];

    triple<Type> share;
    for (label i = 0; i < 3; ++i)
    {
        share[i] = (1 - t)*voronoi[i] + t*adaptive[i]/adaptiveSum;
    }
    return share;
}


// Both scalar types, so that the scheme can be used without the selector
template Foam::vertexShares
Foam::areaSchemes::consistentGAC::sharesOf(const triangleShape&) const;
template Foam::dualVertexShares
Foam::areaSchemes::consistentGAC::sharesOf(const dualTriangleShape&) const;

// ************************************************************************* //
