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
    Foam::curvatureOutput

Description
    Files of a curvature evaluation, shared by the utilities and the
    function object; what they hold is a selection of the table of
    curvatureQuantity, under the quantities' labels:
    - csv: one row per point, in point order, 17 significant digits,
      header x,y,z then the selected point quantities (default
      H,K,k1,k2,totalCurvature,flags; a vector takes three columns
      label_x,label_y,label_z)
    - VTK (.vtp): the surface with the selected point quantities as point
      data and face quantities as cell data, for ParaView: XML PolyData,
      ascii, Float64 with 17 significant digits like the csv (OpenFOAM's
      own VTK writer stores Float32)
    The summary the utilities print is curvatureReport's.

SourceFiles
    curvatureOutput.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureOutput_H
#define curvatureOutput_H

#include "curvatureConstraint.H"
#include "curvatureQuantity.H"
#include "patchSurface.H"
#include "pointField.H"
#include "fileName.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureOutput
{

//- Write the selected point quantities as csv
void writeCsv
(
    const fileName& file,
    const pointField& points,
    const curvatureConstraint& constraint,
    const curvatureQuantity::selection& quantities
);

//- Write the surface with the selected quantities as VTK polydata
void writeVtk
(
    const fileName& file,
    const pointField& points,
    const faceList& faces,
    const curvatureConstraint& constraint,
    const curvatureQuantity::selection& quantities
);

//- The same for the surface of patches: in parallel one file, written by
//  the master, of the surface merged over processors (each shared point
//  once), as OpenFOAM's surface writers write (collective)
void writeVtk
(
    const fileName& file,
    const patchSurface& surface,
    const curvatureConstraint& constraint,
    const curvatureQuantity::selection& quantities
);

} // End namespace curvatureOutput
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
