/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "nodalCurvature.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::nodalCurvature::resize(const label n)
{
    H.setSize(n);
    K.setSize(n);
    k1.setSize(n);
    k2.setSize(n);
    totalCurvature.setSize(n);
    normal.setSize(n);
    area.setSize(n);
    flags.setSize(n);

    H = Zero;
    K = Zero;
    k1 = Zero;
    k2 = Zero;
    totalCurvature = Zero;
    normal = Zero;
    area = Zero;
    flags = 0;
}


// ************************************************************************* //
