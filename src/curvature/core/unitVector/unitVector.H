/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

Namespace
    Foam::unitVector

Description
    The normalisation u = v/|v| that every normal of the library is made
    by (node normals, face normals, section normals, the radial direction
    of a wedge point), and its one vector-Jacobian product:
        dC/dv = (I - u u) dC/du / |v|
    A zero (or non-finite) v has no direction: u = 0, and its adjoint 0.

SourceFiles
    unitVector.H

\*---------------------------------------------------------------------------*/

#ifndef unitVector_H
#define unitVector_H

#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace unitVector
{

//- v/|v|, or zero where |v| is not > 0
inline vector of(const vector& v)
{
    const scalar magV = mag(v);
    return std::isgreater(magV, scalar(0)) ? v/magV : vector(Zero);
}

//- The adjoint of u = v/|v|: dC/dv from dC/du (zero where |v| is not > 0)
inline vector adjoint(const vector& v, const vector& dCdu)
{
    const scalar magV = mag(v);
    if (!std::isgreater(magV, scalar(0)))
    {
        return Zero;
    }
    const vector u(v/magV);
    return (dCdu - (dCdu & u)*u)/magV;
}

} // End namespace unitVector
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
