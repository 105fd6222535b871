/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

Class
    Foam::fieldBundle

Description
    Per-point (or per-edge) fields that travel in one exchange: the kernels
    add their partial sums to a bundle, and the caller completes them over
    processors and copies (pointSynchroniser::sumCopies, sumEdgeCopies),
    all in one exchange.  The bundle holds references: the fields are
    completed in place.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef fieldBundle_H
#define fieldBundle_H

#include "scalarField.H"
#include "vectorField.H"
#include "UPtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class fieldBundle Declaration
\*---------------------------------------------------------------------------*/

//- Per-point (or per-edge) fields that travel in one exchange: their
//  values at the shared items are packed into one row per item
class fieldBundle
{
public:

    // Public Data

        UPtrList<scalarField> scalars;
        UPtrList<vectorField> vectors;


    // Member Functions

        fieldBundle& add(scalarField& values)
        {
            scalars.append(&values);
            return *this;
        }

        fieldBundle& add(vectorField& values)
        {
            vectors.append(&values);
            return *this;
        }

        //- Scalars per item
        label nColumns() const { return scalars.size() + 3*vectors.size(); }
};


} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
