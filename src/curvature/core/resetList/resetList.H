/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

Function
    Foam::resetList

Description
    A list of n zeros, reusing its storage: the start of every sum the
    kernels accumulate.

SourceFiles
    resetList.H

\*---------------------------------------------------------------------------*/

#ifndef resetList_H
#define resetList_H

#include "List.H"
#include "zero.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class T>
inline void resetList(List<T>& values, const label n)
{
    values.setSize(n);
    values = Zero;
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
