/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "boundedQP.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

bool Foam::optimisationKernels::choleskyDecompose(scalarSquareMatrix& A)
{
    const label n = A.n();
    for (label j = 0; j < n; ++j)
    {
        scalar diagonal = A(j, j);
        for (label k = 0; k < j; ++k)
        {
            diagonal -= sqr(A(j, k));
        }
        if (!(diagonal > 0) || !std::isfinite(diagonal))
        {
            return false;
        }
        A(j, j) = sqrt(diagonal);
        for (label i = j + 1; i < n; ++i)
        {
            scalar sum = A(i, j);
            for (label k = 0; k < j; ++k)
            {
                sum -= A(i, k)*A(j, k);
            }
            A(i, j) = sum/A(j, j);
        }
        for (label i = 0; i < j; ++i)
        {
            A(i, j) = 0;
        }
    }
    return true;
}


Foam::tmp<Foam::scalarField> Foam::optimisationKernels::choleskySolve
(
    const scalarSquareMatrix& L,
    const scalarUList& b
)
{
    const label n = L.n();
    auto tx = tmp<scalarField>::New(b);
    scalarField& x = tx.ref();

    // L y = b, then L^T x = y
    for (label i = 0; i < n; ++i)
    {
        scalar sum = x[i];
        for (label k = 0; k < i; ++k)
        {
            sum -= L(i, k)*x[k];
        }
        x[i] = sum/L(i, i);
    }
    for (label i = n - 1; i >= 0; --i)
    {
        scalar sum = x[i];
        for (label k = i + 1; k < n; ++k)
        {
            sum -= L(k, i)*x[k];
        }
        x[i] = sum/L(i, i);
    }
    return tx;
}


Foam::label Foam::optimisationKernels::boundedQP
(
    const scalarSquareMatrix& M,
    const scalarUList& r,
    const scalarUList& upper,
    scalarField& x,
    const label maxSteps
)
{
    enum class state { atLower, atUpper, free };

    const label n = r.size();
    x.setSize(n);
    x = Zero;
    List<state> states(n, state::atLower);

    scalar largestDiagonal = 0;
    for (label i = 0; i < n; ++i)
    {
        largestDiagonal = max(largestDiagonal, M(i, i));
    }
    // Dependent constraint gradients make M singular: the smallest shift
    // that keeps the free subproblems solvable
    const scalar shift = largestDiagonal > 0 ? 1e-13*largestDiagonal : 1;

    auto gradient = [&](const label i)
    {
        scalar sum = shift*x[i] - r[i];
        for (label j = 0; j < n; ++j)
        {
            sum += M(i, j)*x[j];
        }
        return sum;
    };

    for (label step = 0; step < maxSteps; ++step)
    {
        labelList freeVars;
        for (label i = 0; i < n; ++i)
        {
            if (states[i] == state::free)
            {
                freeVars.append(i);
            }
        }

        if (freeVars.size())
        {
            // The minimiser z of the subproblem in the free variables,
            // the others held at their bounds
            const label nFree = freeVars.size();
            scalarSquareMatrix reduced(nFree, Zero);
            scalarField rhs(nFree);
            forAll(freeVars, a)
            {
                const label i = freeVars[a];
                rhs[a] = r[i];
                for (label j = 0; j < n; ++j)
                {
                    if (states[j] != state::free)
                    {
                        rhs[a] -= M(i, j)*x[j];
                    }
                }
                forAll(freeVars, b)
                {
                    reduced(a, b) = M(i, freeVars[b]);
                }
                reduced(a, a) += shift;
            }
            if (!choleskyDecompose(reduced))
            {
                return -1;
            }
            const scalarField z(choleskySolve(reduced, rhs));

            // The step towards z, up to the first bound met
            scalar fraction = 1;
            label blocking = -1;
            state blockingState = state::atLower;
            forAll(freeVars, a)
            {
                const label i = freeVars[a];
                if (z[a] < 0 && x[i] - z[a] > 0)
                {
                    const scalar t = x[i]/(x[i] - z[a]);
                    if (t < fraction)
                    {
                        fraction = t;
                        blocking = i;
                        blockingState = state::atLower;
                    }
                }
                else if (z[a] > upper[i] && z[a] - x[i] > 0)
                {
                    const scalar t = (upper[i] - x[i])/(z[a] - x[i]);
                    if (t < fraction)
                    {
                        fraction = t;
                        blocking = i;
                        blockingState = state::atUpper;
                    }
                }
            }
            forAll(freeVars, a)
            {
                const label i = freeVars[a];
                x[i] += fraction*(z[a] - x[i]);
            }
            if (blocking >= 0)
            {
                states[blocking] = blockingState;
                x[blocking] =
                    blockingState == state::atLower ? 0 : upper[blocking];
                continue;
            }
        }

        // At the subproblem's minimum: free the fixed variable whose bound
        // multiplier has the wrong sign, the most negative one first
        scalar scale = VSMALL;
        for (label i = 0; i < n; ++i)
        {
            scale = max(scale, mag(r[i]));
            scale = max(scale, (largestDiagonal + shift)*mag(x[i]));
        }
        label release = -1;
        scalar worst = 1e-12*scale;
        for (label i = 0; i < n; ++i)
        {
            if (states[i] == state::free)
            {
                continue;
            }
            const scalar g = gradient(i);
            const scalar violation =
                states[i] == state::atLower ? -g : g;
            if (violation > worst)
            {
                worst = violation;
                release = i;
            }
        }
        if (release < 0)
        {
            return step;
        }
        states[release] = state::free;
    }

    return -1;
}

// ************************************************************************* //
