/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

\*---------------------------------------------------------------------------*/

#include "faceShape.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::scalar Foam::faceShape::obtuseAngle(const label nCorners)
{
    const scalar regularCorner = 180*scalar(nCorners - 2)/nCorners;
    return min(regularCorner + obtuseExcess, maxObtuseAngle);
}


unsigned char Foam::faceShape::of
(
    const face& f,
    const pointField& points
)
{
    // cos^2 of the threshold by number of corners: faces have few
    static const List<scalar> sqrCosObtuseOf = []()
    {
        List<scalar> table(33);
        forAll(table, n)
        {
            const scalar c =
                std::cos(obtuseAngle(max(n, 3))*constant::mathematical::pi/180);
            table[n] = c*c;
        }
        return table;
    }();
    constexpr scalar sqrStretched = stretchedRatio*stretchedRatio;

    const label n = f.size();
    const scalar sqrCosObtuse =
        sqrCosObtuseOf[min(n, sqrCosObtuseOf.size() - 1)];
    bool obtuse = false;
    scalar shortest = GREAT;
    scalar longest = 0;

    // The edge into each corner, then the edge out of it
    vector in = points[f[0]] - points[f[n - 1]];
    scalar sqrIn = magSqr(in);
    for (label k = 0; k < n; ++k)
    {
        const label next = k + 1 == n ? 0 : k + 1;
        const vector out = points[f[next]] - points[f[k]];
        const scalar sqrOut = magSqr(out);

        // A non-finite point has no shape (it is flagged nonFinite); no
        // comparison with a NaN, which traps under FOAM_SIGFPE
        if (!std::isfinite(sqrIn) || !std::isfinite(sqrOut))
        {
            return 0;
        }
        shortest = min(shortest, sqrOut);
        longest = max(longest, sqrOut);

        // The corner between -in and out
        const scalar dot = -(in & out);
        obtuse = obtuse || (dot < 0 && dot*dot > sqrCosObtuse*sqrIn*sqrOut);

        in = out;
        sqrIn = sqrOut;
    }

    // A zero edge is the degenerate flag's (collapsed), not a stretch
    const bool stretched = shortest > 0 && longest > sqrStretched*shortest;
    const bool collapsed = !(shortest > sqr(collapsedRatio)*longest);
    return
        (obtuse ? obtuseFace : 0) | (stretched ? stretchedFace : 0)
      | (collapsed ? collapsedFace : 0);
}


void Foam::faceShape::countAtPoints
(
    const UList<face>& faces,
    const UList<unsigned char>& shapes,
    scalarField& obtuseFaces,
    scalarField& stretchedFaces,
    scalarField& collapsedFaces
)
{
    forAll(faces, facei)
    {
        const unsigned char shape = shapes[facei];
        if (shape)
        {
            const bool obtuse = shape & obtuseFace;
            const bool stretched = shape & stretchedFace;
            const bool collapsed = shape & collapsedFace;
            for (const label pointi : faces[facei])
            {
                obtuseFaces[pointi] += obtuse;
                stretchedFaces[pointi] += stretched;
                collapsedFaces[pointi] += collapsed;
            }
        }
    }
}


// ************************************************************************* //
