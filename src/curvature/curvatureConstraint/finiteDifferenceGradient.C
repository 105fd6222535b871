/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    TEMPORARY implementation of curvatureConstraint::pointGradient(): central
    differences of the constraint value over the coordinates of every point.
    It exists so that the adjoint chain (libcurvatureAdjoint) works and is
    tested end to end before the analytic reverse pass lands; that pass
    replaces this file and keeps the interface (evaluate(..., gradient),
    pointGradient()).  Cost: 6 evaluations per point, fine for the test and
    tutorial patches only.
\*---------------------------------------------------------------------------*/

#include "curvatureConstraint.H"
#include "boundBox.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::vectorField>
Foam::curvatureConstraint::finiteDifferenceGradient
(
    const surfaceTopology& topology,
    const pointField& points,
    const pointSynchroniser& synchroniser,
    const bool normalsIntoFluid
)
{
    auto tgradient = tmp<vectorField>::New(points.size(), Zero);
    vectorField& gradient = tgradient.ref();

    // The same step in every decomposition.  Small, because the value has
    // kinks (the clamp of H^2 - K at flat points) that make the error of
    // central differences first order in h: measured on the sbend walls,
    // 1e-9 of the size gives dC/db within 3e-6 of differences in b
    const scalar h = 1e-9*boundBox(points, true).mag();
    if (!(h > 0))
    {
        return tgradient;
    }

    const boolList& counted = synchroniser.counted();

    // Processor by processor, point by point, so that every processor
    // takes part in each (collective) evaluation; the copies of a shared
    // point move together (the synchroniser's sum spreads the step)
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        const bool here = (Pstream::myProcNo() == proci);
        const label nPoints =
            returnReduce(here ? points.size() : 0, sumOp<label>());

        for (label pointi = 0; pointi < nPoints; ++pointi)
        {
            const bool mine = here && counted[pointi];
            if (!returnReduce(mine, orOp<bool>()))
            {
                continue;
            }
            for (direction d = 0; d < vector::nComponents; ++d)
            {
                vectorField step(points.size(), Zero);
                if (mine)
                {
                    step[pointi].component(d) = h;
                }
                synchroniser.sum(step);

                evaluate
                (
                    topology, pointField(points + step), synchroniser,
                    normalsIntoFluid
                );
                const scalar plus = value_;
                evaluate
                (
                    topology, pointField(points - step), synchroniser,
                    normalsIntoFluid
                );
                if (mine)
                {
                    gradient[pointi].component(d) = (plus - value_)/(2*h);
                }
            }
        }
    }

    // Each point's derivative was taken by its counting copy only
    synchroniser.sum(gradient);

    return tgradient;
}

// ************************************************************************* //
