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
    Foam::listReduce

Description
    Element-wise reduction of a list over all processors, the result on
    every processor.  The one version-specific call of the libraries:
    v2206 renamed listCombineGather + listCombineScatter to
    listCombineReduce.

SourceFiles
    listReduce.H

\*---------------------------------------------------------------------------*/

#ifndef listReduce_H
#define listReduce_H

#include "Pstream.H"
#include "List.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class T, class CombineOp>
inline void listReduce(List<T>& values, const CombineOp& cop)
{
    if (!Pstream::parRun())
    {
        return;
    }
#if OPENFOAM >= 2206
    Pstream::listCombineReduce(values, cop);
#else
    Pstream::listCombineGather(values, cop);
    Pstream::listCombineScatter(values);
#endif
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
