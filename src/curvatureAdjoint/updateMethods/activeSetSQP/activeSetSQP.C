/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "activeSetSQP.H"
#include "boundedQP.H"
#include "IOmanip.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(activeSetSQP, 0);
    addToRunTimeSelectionTable
    (
        updateMethod,
        activeSetSQP,
        dictionary
    );
    addToRunTimeSelectionTable
    (
        constrainedOptimisationMethod,
        activeSetSQP,
        dictionary
    );
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::activeSetSQP::checkCoefficients() const
{
    const wordList valid
    ({
        "etaHessian", "scaleFirstHessian", "dampingThreshold",
        "elasticFactor", "meritMargin", "maxStepRatio",
        "activeDesignVariables"
    });
    const dictionary coeffs(dict_.subOrEmptyDict(type()));
    for (const entry& e : coeffs)
    {
        if (!valid.found(e.keyword()))
        {
            FatalIOErrorInFunction(coeffs)
                << "Unknown entry " << e.keyword() << " of " << type() << nl
                << "Valid entries: " << flatOutput(valid) << nl
                << exit(FatalIOError);
        }
    }
    if (!(etaHessian_ > 0))
    {
        FatalIOErrorInFunction(coeffs)
            << "etaHessian " << etaHessian_ << " must be > 0 (default 1)"
            << exit(FatalIOError);
    }
    if (!(dampingThreshold_ >= 0 && dampingThreshold_ < 1))
    {
        FatalIOErrorInFunction(coeffs)
            << "dampingThreshold " << dampingThreshold_
            << " must lie in [0, 1) (default 0.2)" << exit(FatalIOError);
    }
    if (!(maxStepRatio_ >= 0))
    {
        FatalIOErrorInFunction(coeffs)
            << "maxStepRatio " << maxStepRatio_ << " must be >= 0 (0: no"
            << " trust region; default 1)" << exit(FatalIOError);
    }
    if (!(elasticFactor_ > 0) || !(meritMargin_ >= 0))
    {
        FatalIOErrorInFunction(coeffs)
            << "elasticFactor " << elasticFactor_ << " must be > 0 and"
            << " meritMargin " << meritMargin_ << " >= 0 (defaults 1e4, 0.1)"
            << exit(FatalIOError);
    }
}


void Foam::activeSetSQP::allocate()
{
    if (activeDesignVars_.empty())
    {
        activeDesignVars_ = identity(objectiveDerivatives_.size());
    }

    // With a given eta the first step is eta times the steepest descent,
    // as v1912's SQP makes it; without, the framework scales it afterwards
    Hessian_ = SquareMatrix<scalar>(activeDesignVars_.size(), I);
    if (initialEtaSet_)
    {
        Hessian_ /= eta_;
    }

    lamdas_.setSize(constraintDerivatives_.size());
    lamdas_ = Zero;
    correction_.setSize(objectiveDerivatives_.size());
    correction_ = Zero;
}


void Foam::activeSetSQP::updateHessian()
{
    const label n = activeDesignVars_.size();
    const scalarField s(correctionOld_, activeDesignVars_);

    // y of the Lagrangian with the newest multipliers (Nocedal-Wright
    // eq. 18.13); the multipliers of inactive constraints are zero
    scalarField y
    (
        scalarField(objectiveDerivatives_, activeDesignVars_)
      - scalarField(objectiveDerivativesOld_, activeDesignVars_)
    );
    forAll(lamdas_, i)
    {
        y +=
            lamdas_[i]
           *(
                scalarField(constraintDerivatives_[i], activeDesignVars_)
              - scalarField(constraintDerivativesOld_[i], activeDesignVars_)
            );
    }

    const scalar ss = globalSum(s*s);
    if (!(ss > 0))
    {
        // No step was taken: nothing to learn
        return;
    }
    const scalar ys = globalSum(y*s);

    if (counter_ == 1 && scaleFirstHessian_)
    {
        if (ys > 0)
        {
            // Nocedal-Wright eq. 6.20
            const scalar scale = globalSum(y*y)/ys;
            Info<< type() << ": first Hessian scaled to " << scale << " I"
                << endl;
            Hessian_ = SquareMatrix<scalar>(n, I);
            Hessian_ *= scale;
        }
        else
        {
            WarningInFunction
                << "y^T s = " << ys << " <= 0: the Lagrangian's gradient"
                << " did not grow along the first step (no curvature to"
                << " scale the Hessian by), so B stays as it started"
                << " (I, or I/eta with etaHessian) and the damped update"
                << " below keeps it positive.  Nothing to do unless the"
                << " steps stay too small or too large: then set etaHessian"
                << endl;
        }
    }

    scalarField Bs(n, Zero);
    for (label i = 0; i < n; ++i)
    {
        for (label j = 0; j < n; ++j)
        {
            Bs[i] += Hessian_(i, j)*s[j];
        }
    }
    const scalar sBs = globalSum(s*Bs);

    // Powell's damping (Nocedal-Wright procedure 18.2)
    scalar theta = 1;
    if (ys < dampingThreshold_*sBs)
    {
        theta = (1 - dampingThreshold_)*sBs/(sBs - ys);
        Info<< type() << ": y^T s below " << dampingThreshold_
            << " s^T B s, damped BFGS update (theta " << theta << ")"
            << endl;
    }
    const scalarField r(theta*y + (1 - theta)*Bs);
    const scalar sr = globalSum(s*r);
    if (!(sBs > 0) || !(sr > 0) || !std::isfinite(sr))
    {
        // Steps at round-off (converged): nothing reliable to learn
        return;
    }

    for (label i = 0; i < n; ++i)
    {
        for (label j = 0; j < n; ++j)
        {
            Hessian_(i, j) += r[i]*r[j]/sr - Bs[i]*Bs[j]/sBs;
        }
    }
}


Foam::scalar Foam::activeSetSQP::largestChange(const scalarField& step) const
{
    scalar result = step.size() ? max(mag(step)) : 0;
    if (globalSum_)
    {
        reduce(result, maxOp<scalar>());
    }
    return result;
}


void Foam::activeSetSQP::solveSubproblem()
{
    using namespace optimisationKernels;

    const label n = activeDesignVars_.size();
    const label nConstraints = constraintDerivatives_.size();
    const scalarField g(objectiveDerivatives_, activeDesignVars_);
    PtrList<scalarField> a(nConstraints);
    forAll(a, i)
    {
        a.set
        (
            i, new scalarField(constraintDerivatives_[i], activeDesignVars_)
        );
    }

    {
        scalarSquareMatrix factor(Hessian_);
        if (!choleskyDecompose(factor))
        {
            // Round-off after many damped updates: restart from the
            // scaled identity of the same trace
            scalar trace = 0;
            for (label i = 0; i < n; ++i)
            {
                trace += Hessian_(i, i);
            }
            WarningInFunction
                << "The Hessian approximation is not positive definite:"
                << " reset to its mean diagonal" << endl;
            Hessian_ = SquareMatrix<scalar>(n, I);
            Hessian_ *= max(trace/n, SMALL);
        }
    }

    // A first step that the framework scales afterwards (to
    // maxAllowedDisplacement) is a direction: satisfied constraints stay
    // out, violated ones may not grow (a_i^T d <= 0), so that no scaling
    // makes it cross a bound it did not see
    const bool direction = counter_ == 0 && !initialEtaSet_;

    // The multipliers' bounds: none, but zero for the constraints the
    // subproblem leaves out; and the elastic bounds, for subproblems whose
    // linearised constraints contradict each other
    scalarField c(nConstraints);
    scalarField upper(nConstraints, GREAT);
    scalarField elastic(nConstraints);
    const scalar magG = sqrt(globalSum(g*g));
    forAll(a, i)
    {
        c[i] = direction ? 0 : cValues_[i];
        const scalar magA = sqrt(globalSum(a[i]*a[i]));
        elastic[i] = magA > 0 ? elasticFactor_*max(magG, SMALL)/magA : 0;
        if (!(magA > 0) || (direction && cValues_[i] < 0))
        {
            upper[i] = 0;
        }
        if (!(magA > 0) && cValues_[i] > 0)
        {
            WarningInFunction
                << "Constraint " << i << " is violated (" << cValues_[i]
                << ") but its gradient is zero: no step can reduce it"
                << endl;
        }
    }

    // The subproblem with the Hessian B + shift I, through its dual:
    // 1/2 lamda^T (A W A^T) lamda - lamda^T (c - A W g), W = (B + shift I)^-1,
    // the multipliers bounded by bounds
    scalarField step;
    label dualSteps = 0;
    scalarField rhs(nConstraints);
    auto solve = [&](const scalar shift, const scalarField& bounds)
    {
        scalarSquareMatrix factor(Hessian_);
        for (label i = 0; i < n; ++i)
        {
            factor(i, i) += shift;
        }
        choleskyDecompose(factor);

        const scalarField Wg(choleskySolve(factor, g));
        PtrList<scalarField> Wa(nConstraints);
        forAll(a, i)
        {
            Wa.set(i, new scalarField(choleskySolve(factor, a[i])));
        }
        scalarSquareMatrix AWA(nConstraints, Zero);
        forAll(a, i)
        {
            for (label j = 0; j < nConstraints; ++j)
            {
                AWA(i, j) = globalSum(a[i]*Wa[j]);
            }
            rhs[i] = c[i] - globalSum(a[i]*Wg);
        }

        dualSteps = boundedQP(AWA, rhs, bounds, lamdas_);
        step = -Wg;
        forAll(Wa, i)
        {
            step -= lamdas_[i]*Wa[i];
        }
        return largestChange(step);
    };

    // The quasi-Newton step.  A feasible subproblem meets its linearised
    // constraints but for the dual's regularisation (1e-13 of its scale:
    // boundedQP); an infeasible one misses them by the size of the dual's
    // right-hand side, and takes the elastic bounds: the l1-penalised
    // subproblem
    scalar length = solve(0, upper);
    elasticMode_ = false;
    forAll(a, i)
    {
        const scalar change = globalSum(a[i]*step);
        const scalar scale = mag(c[i]) + mag(change) + mag(rhs[i]);
        if (upper[i] > 0 && c[i] + change > 1e-6*scale + VSMALL)
        {
            elasticMode_ = true;
        }
    }
    scalarField bounds(elasticMode_ ? min(upper, elastic)() : upper);
    if (elasticMode_)
    {
        length = solve(0, bounds);
    }

    // The trust region: no step larger than the first (Levenberg-
    // Marquardt, Nocedal-Wright section 4.3, with the subproblem's
    // constraints): the smallest shift that brings the step within
    // maxStep_, to 2 %.  Its subproblems are elastic (the multipliers
    // bounded by u_i = elasticFactor |g|/|a_i|): as the shift grows, a
    // restoration needs ever larger multipliers to fit, and a bound of the
    // order of the quasi-Newton step's multipliers stalls it short of the
    // bound (measured on the sbend, bound below the start: 1.4 % over it
    // after six cycles, against held within 1.3 % from cycle 4 with u_i)
    shift_ = 0;
    if (length > maxStep_ && maxStep_ > 0)
    {
        bounds = min(upper, elastic);

        scalar trace = 0;
        for (label i = 0; i < n; ++i)
        {
            trace += Hessian_(i, i);
        }
        const scalar scale = max(trace/n, SMALL);
        scalar lower = 0;
        scalar upperShift = 1e-6*scale;
        while
        (
            solve(upperShift, bounds) > maxStep_
         && upperShift < 1e12*scale
        )
        {
            lower = upperShift;
            upperShift *= 10;
        }
        for
        (
            label iter = 0;
            iter < 40 && (lower == 0 || upperShift > 1.02*lower);
            ++iter
        )
        {
            const scalar middle =
                lower > 0 ? sqrt(lower*upperShift) : 0.1*upperShift;
            if (solve(middle, bounds) > maxStep_)
            {
                lower = middle;
            }
            else
            {
                upperShift = middle;
            }
        }
        shift_ = upperShift;
        length = solve(shift_, bounds);
        if (length > maxStep_)
        {
            // Not even the penalised steepest descent fits: the part of it
            // that does
            step *= maxStep_/length;
        }
    }
    if (dualSteps < 0)
    {
        WarningInFunction
            << "The dual subproblem did not converge; its last iterate is"
            << " used" << endl;
    }
    step *= etaHessian_;

    correction_ = Zero;
    correction_.rmap(step, activeDesignVars_);

    // What the subproblem predicts, for the log
    Info<< type() << ": multipliers (";
    forAll(lamdas_, i)
    {
        Info<< (i ? " " : "") << lamdas_[i];
    }
    Info<< "), largest change " << largestChange(step);
    if (maxStep_ > 0)
    {
        Info<< " (at most " << maxStep_ << ", shift " << shift_ << ')';
    }
    Info<< nl;
    forAll(a, i)
    {
        const scalar predicted = cValues_[i] + globalSum(a[i]*step);
        Info<< "    constraint " << i << ": c = " << cValues_[i]
            << ", linearised after the step " << predicted
            << (lamdas_[i] > 0
                ? ", active (multiplier > 0)"
                : ", inactive (multiplier 0: the step needs no push from it)")
            << (cValues_[i] > 0 ? ", violated" : "")
            << (elasticMode_ ? " (elastic: the linearised constraints"
                " contradict each other)" : "")
            << nl;
    }
    Info<< endl;
}


Foam::scalar Foam::activeSetSQP::violation() const
{
    scalar sum = 0;
    for (const scalar c : cValues_)
    {
        sum += max(c, scalar(0));
    }
    return sum;
}


void Foam::activeSetSQP::readFromDict()
{
    if (optMethodIODict_.headerOk())
    {
        optMethodIODict_.readEntry("Hessian", Hessian_);
        optMethodIODict_.readEntry
        (
            "objectiveDerivativesOld", objectiveDerivativesOld_
        );
        optMethodIODict_.readEntry
        (
            "constraintDerivativesOld", constraintDerivativesOld_
        );
        optMethodIODict_.readEntry("correctionOld", correctionOld_);
        optMethodIODict_.readEntry("lamdas", lamdas_);
        optMethodIODict_.readEntry("mu", mu_);
        optMethodIODict_.readEntry("maxStep", maxStep_);
        optMethodIODict_.readEntry("counter", counter_);

        correction_ = correctionOld_;
        if (activeDesignVars_.empty())
        {
            activeDesignVars_ = identity(correctionOld_.size());
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::activeSetSQP::activeSetSQP(const fvMesh& mesh, const dictionary& dict)
:
    constrainedOptimisationMethod(mesh, dict),
    etaHessian_(coeffsDict().getOrDefault<scalar>("etaHessian", 1)),
    scaleFirstHessian_
    (
        coeffsDict().getOrDefault<bool>("scaleFirstHessian", true)
    ),
    dampingThreshold_
    (
        coeffsDict().getOrDefault<scalar>("dampingThreshold", 0.2)
    ),
    elasticFactor_(coeffsDict().getOrDefault<scalar>("elasticFactor", 1e4)),
    meritMargin_(coeffsDict().getOrDefault<scalar>("meritMargin", 0.1)),
    maxStepRatio_(coeffsDict().getOrDefault<scalar>("maxStepRatio", 1)),
    activeDesignVars_
    (
        coeffsDict().getOrDefault<labelList>
        (
            "activeDesignVariables", labelList()
        )
    ),
    mu_(0),
    maxStep_(-1),
    shift_(0),
    elasticMode_(false),
    counter_(0),
    historyFolder_
    (
        mesh_.time().globalPath()/"optimisation"/"objective"
       /mesh_.time().timeName()
    )
{
    checkCoefficients();
    if (Pstream::master())
    {
        mkDir(historyFolder_);
    }
    readFromDict();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::activeSetSQP::computeCorrection()
{
    if (Hessian_.empty())
    {
        allocate();
    }
    else
    {
        if
        (
            constraintDerivatives_.size() != lamdas_.size()
         || objectiveDerivatives_.size() != correction_.size()
        )
        {
            FatalErrorInFunction
                << type() << " was started with " << lamdas_.size()
                << " constraints and " << correction_.size()
                << " design variables, now there are "
                << constraintDerivatives_.size() << " and "
                << objectiveDerivatives_.size() << exit(FatalError);
        }
        // The step applied since: the framework's eta, a line search
        // (updateOldCorrection) and shapeOptimisation::update() all leave
        // it in correction_
        correctionOld_ = correction_;
        updateHessian();
    }

    // The trust region from the first step, which maxAllowedDisplacement
    // (or eta) sized
    if (counter_ == 1 && maxStep_ < 0)
    {
        maxStep_ = maxStepRatio_*largestChange(correctionOld_);
    }

    solveSubproblem();

    // The l1 merit's penalty must exceed the multipliers (Nocedal-Wright
    // eq. 18.32) for the step to descend it
    const scalar largest = lamdas_.size() ? max(lamdas_) : 0;
    mu_ = max(mu_, (1 + meritMargin_)*largest);

    objectiveDerivativesOld_ = objectiveDerivatives_;
    constraintDerivativesOld_.setSize(constraintDerivatives_.size());
    forAll(constraintDerivatives_, i)
    {
        constraintDerivativesOld_[i] = constraintDerivatives_[i];
    }
    ++counter_;
}


Foam::scalar Foam::activeSetSQP::computeMeritFunction()
{
    return objectiveValue_ + mu_*violation();
}


Foam::scalar Foam::activeSetSQP::meritFunctionDirectionalDerivative()
{
    return globalSum(objectiveDerivatives_*correction_) - mu_*violation();
}


void Foam::activeSetSQP::write()
{
    optMethodIODict_.add<SquareMatrix<scalar>>("Hessian", Hessian_, true);
    optMethodIODict_.add<scalarField>
    (
        "objectiveDerivativesOld", objectiveDerivativesOld_, true
    );
    optMethodIODict_.add<List<scalarField>>
    (
        "constraintDerivativesOld", constraintDerivativesOld_, true
    );
    // The step as applied (after the framework's eta and line search)
    optMethodIODict_.add<scalarField>("correctionOld", correction_, true);
    optMethodIODict_.add<scalarField>("lamdas", lamdas_, true);
    optMethodIODict_.add<scalar>("mu", mu_, true);
    optMethodIODict_.add<scalar>("maxStep", maxStep_, true);
    optMethodIODict_.add<label>("counter", counter_, true);

    updateMethod::write();

    if (Pstream::master())
    {
        const unsigned int width = IOstream::defaultPrecision() + 6;
        if (!historyFile_.valid())
        {
            historyFile_.reset
            (
                new OFstream(historyFolder_/word("activeSetSQP"))
            );
            OFstream& os = historyFile_();
            os  << "# cycle, J, then c_i and lambda_i of each constraint,"
                << " the number active, mu, the l1 merit" << nl
                << setw(1) << "#" << ' ' << setw(width) << "J";
            forAll(cValues_, i)
            {
                os  << ' ' << setw(width) << ("c" + Foam::name(i))
                    << ' ' << setw(width) << ("lambda" + Foam::name(i));
            }
            os  << ' ' << setw(width) << "nActive" << ' ' << setw(width)
                << "mu" << ' ' << setw(width) << "merit" << endl;
        }

        // The values and multipliers of the design the step started from
        OFstream& os = historyFile_();
        label nActive = 0;
        os  << setw(1) << mesh_.time().value() - 1 << ' '
            << setw(width) << objectiveValue_;
        forAll(cValues_, i)
        {
            os  << ' ' << setw(width) << cValues_[i]
                << ' ' << setw(width) << lamdas_[i];
            nActive += (lamdas_[i] > 0);
        }
        os  << ' ' << setw(width) << nActive << ' ' << setw(width) << mu_
            << ' ' << setw(width) << computeMeritFunction() << endl;
    }
}


// ************************************************************************* //
