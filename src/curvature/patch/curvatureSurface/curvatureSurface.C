/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureSurface.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureSurface::curvatureSurface
(
    const UList<face>& faces,
    const label nPoints,
    const surfaceTopology::polygonTreatment polygons
)
:
    topology_(new surfaceTopology(faces, nPoints, polygons)),
    synchroniser_(new pointSynchroniser(nPoints)),
    completion_(),
    faceGroupStarts_({0, faces.size()})
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::curvatureSurface::completeRingSums(fieldBundle& fields) const
{
    synchroniser_->sumCopies(fields);
    for (scalarField& values : fields.scalars)
    {
        completion_.mirror(values);
    }
    for (vectorField& values : fields.vectors)
    {
        completion_.mirror(values);
    }
}

// ************************************************************************* //
