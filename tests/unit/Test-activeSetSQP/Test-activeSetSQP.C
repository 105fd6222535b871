/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    Test-activeSetSQP

Description
    The activeSetSQP update method on small analytic problems with known
    KKT points, outside CFD, for tests/test_activeSetSQP.py.  The method is
    selected by name from v1912's updateMethod table (as optimisationDict
    selects it), on the mesh of the case given (a single cell does), and
    iterated the way v1912's steadyOptimisation and shapeOptimisation
    drive it: the values and derivatives are set, returnCorrection() is
    taken, the first direction is scaled to a largest change of
    maxAllowedDisplacement (eta, unless given), a backtracking Armijo line
    search on the method's merit function where the problem asks for one,
    and updateOldCorrection() with the step applied.

    Prints, for each problem and each iteration, a line
        iterate <problem> <k> x <x_1 .. x_n> f <f> c <c_i ..> lambda <..>
    (the values at x_k, the multipliers of the subproblem solved there and
    the merit's directional derivative of the step) and a closing line
        result <problem> <iterations> x <..> c <..> lambda <..>
    Problem names with ":restarted" are the same run written after three
    iterations (write()) and continued by a new method that reads
    <time>/uniform/updateMethodDict.

Usage
    Test-activeSetSQP -case <a case with one cell> [-problem name]
        [-coeffs 'etaHessian 0.8;']

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "activeSetSQP.H"
#include <functional>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

typedef std::function<scalar(const scalarField&)> valueFunction;
typedef std::function<scalarField(const scalarField&)> gradientFunction;

struct function
{
    valueFunction value;
    gradientFunction gradient;
};

struct problem
{
    word name;
    function objective;
    List<function> constraints;
    scalarField start;
    bool lineSearch;
    label iterations;
};

const scalar maxAllowedDisplacement = 0.1;

scalarField vec(std::initializer_list<scalar> list)
{
    return scalarField(List<scalar>(list));
}


// Objectives

function quadratic(const scalarField& target)
{
    return function
    {
        [target](const scalarField& x) { return sum(sqr(x - target)); },
        [target](const scalarField& x) { return scalarField(2*(x - target)); }
    };
}

//- (1 - x)^2 + 100 (y - x^2)^2
function rosenbrock()
{
    return function
    {
        [](const scalarField& x)
        {
            return sqr(1 - x[0]) + 100*sqr(x[1] - sqr(x[0]));
        },
        [](const scalarField& x)
        {
            return vec
            ({
                -2*(1 - x[0]) - 400*x[0]*(x[1] - sqr(x[0])),
                200*(x[1] - sqr(x[0]))
            });
        }
    };
}


// Constraints c(x) <= 0

//- a^T x - b
function linear(const scalarField& a, const scalar b)
{
    return function
    {
        [a, b](const scalarField& x) { return sum(a*x) - b; },
        [a](const scalarField&) { return a; }
    };
}

//- |x|^2 - R^2
function disk(const scalar radius)
{
    return function
    {
        [radius](const scalarField& x) { return sum(sqr(x)) - sqr(radius); },
        [](const scalarField& x) { return scalarField(2*x); }
    };
}


std::vector<problem> problems()
{
    const scalarField target2(vec({2, 1}));
    const scalarField origin2(2, Zero);
    const function line(linear(vec({1, 1}), 2));
    const function farLine(linear(vec({1, 1}), 4));
    const function farRight(linear(vec({1, 0}), 3));
    const scalarField target5(vec({1, 2, 3, 4, 5}));

    return std::vector<problem>
    ({
        // A quadratic and a line: active (KKT (1.5, 0.5), lambda 1),
        // inactive (the unconstrained minimum (2, 1)), with a second,
        // inactive one, and from an infeasible start
        {"quadratic", quadratic(target2), {}, origin2, false, 30},
        {"quadratic1Active", quadratic(target2), {line}, origin2, false, 30},
        {"quadratic1Inactive", quadratic(target2), {farLine}, origin2, false, 30},
        {
            "quadratic2Mixed", quadratic(target2), {line, farRight},
            origin2, false, 30
        },
        {
            "quadratic1Infeasible", quadratic(target2), {line},
            vec({3, 3}), false, 30
        },
        // Both active at (1, 1): the disk of radius sqrt 2 and x <= y,
        // lambda (1, 2), from a start that violates x <= y
        {
            "disk2Active", quadratic(vec({3, 1})),
            {disk(Foam::sqrt(scalar(2))), linear(vec({1, -1}), 0)},
            vec({0, -0.5}), false, 40
        },
        // Five variables, three constraints: sum x <= 10 and x_5 <= 3
        // active (lambda 1.5, 2.5), -x_1 <= 10 inactive
        {
            "quadratic5D3", quadratic(target5),
            {
                linear(vec({1, 1, 1, 1, 1}), 10),
                linear(vec({0, 0, 0, 0, 1}), 3),
                linear(vec({-1, 0, 0, 0, 0}), 10)
            },
            scalarField(5, Zero), false, 60
        },
        // Contradicting constraints x <= 1 and x >= 2: the elastic mode;
        // the least violation (both together: 1 on [1, 2]) nearest the
        // objective's minimum (3, 0) is (2, 0)
        {
            "infeasiblePair", quadratic(vec({3, 0})),
            {linear(vec({1, 0}), 1), linear(vec({-1, 0}), -2)},
            vec({0, 1}), false, 40
        },
        // Rosenbrock in the unit disk (active) and in the disk of radius 2
        // (inactive: the minimum (1, 1)), with the line search
        {"rosenbrock", rosenbrock(), {}, vec({-1.2, 1}), true, 200},
        {
            "rosenbrockDisk", rosenbrock(), {disk(1)},
            vec({-1.2, 1}), true, 200
        },
        {
            "rosenbrockDiskInactive", rosenbrock(), {disk(2)},
            vec({-1.2, 1}), true, 200
        }
    });
}


string row(const scalarField& values)
{
    OStringStream os;
    os.precision(17);
    for (const scalar v : values)
    {
        os << ' ' << v;
    }
    return os.str();
}


//- Values and derivatives of the problem at x, set on the method
void setValues(updateMethod& method, const problem& p, const scalarField& x)
{
    method.setObjectiveValue(p.objective.value(x));
    method.setObjectiveDeriv(p.objective.gradient(x));
    PtrList<scalarField> derivatives(p.constraints.size());
    scalarField values(p.constraints.size());
    forAll(p.constraints, i)
    {
        derivatives.set(i, new scalarField(p.constraints[i].gradient(x)));
        values[i] = p.constraints[i].value(x);
    }
    method.setConstraintDeriv(derivatives);
    method.setConstraintValues(values);
}


void setValuesOnly(updateMethod& method, const problem& p, const scalarField& x)
{
    method.setObjectiveValue(p.objective.value(x));
    scalarField values(p.constraints.size());
    forAll(p.constraints, i)
    {
        values[i] = p.constraints[i].value(x);
    }
    method.setConstraintValues(values);
}


scalarField constraintValues(const problem& p, const scalarField& x)
{
    scalarField values(p.constraints.size());
    forAll(p.constraints, i)
    {
        values[i] = p.constraints[i].value(x);
    }
    return values;
}


//- One cycle of the framework, printed
void cycle
(
    activeSetSQP& method,
    const problem& p,
    scalarField& x,
    const label k,
    const string& name
)
{
    setValues(method, p, x);
    scalarField direction(method.returnCorrection());

    // shapeOptimisation::computeEta: the first direction to the allowed
    // largest change
    if (!method.initialEtaSet())
    {
        const scalar eta = maxAllowedDisplacement/max(mag(direction));
        direction *= eta;
        method.setStep(eta);
        method.initialEtaSet() = true;
    }

    // steadyOptimisation: the merit and its slope before the update
    const scalar merit0 = method.computeMeritFunction();
    const scalar slope = method.meritFunctionDirectionalDerivative();
    scalar step = 1;
    if (p.lineSearch)
    {
        // ArmijoConditions with bisection (v1912's lineSearch)
        for (label iter = 0; iter < 40; ++iter)
        {
            setValuesOnly(method, p, x + step*direction);
            if (method.computeMeritFunction() <= merit0 + 1e-4*step*slope)
            {
                break;
            }
            step *= 0.5;
        }
    }

    Info<< "iterate " << name.c_str() << ' ' << k << " x" << row(x).c_str()
        << " f " << p.objective.value(x)
        << " c" << row(constraintValues(p, x)).c_str()
        << " lambda" << row(method.multipliers()).c_str()
        << " slope " << slope << " step " << step
        << " elastic " << label(method.elasticMode()) << endl;

    const scalarField applied(step*direction);
    method.updateOldCorrection(applied);
    x += applied;
}


//- The method as optimisationDict selects it
autoPtr<updateMethod> newMethod
(
    const fvMesh& mesh,
    const dictionary& coeffs
)
{
    dictionary dict;
    dict.add("method", "activeSetSQP");
    dict.add("activeSetSQP", coeffs);
    return updateMethod::New(mesh, dict);
}


//- The KKT point reached: x, f, c and the multipliers of the subproblem
//  at x
void printResult
(
    activeSetSQP& method,
    const problem& p,
    const scalarField& x,
    const string& name
)
{
    setValues(method, p, x);
    method.returnCorrection();
    Info<< "result " << name.c_str() << ' ' << method.nCycles()
        << " x" << row(x).c_str()
        << " f " << p.objective.value(x)
        << " c" << row(constraintValues(p, x)).c_str()
        << " lambda" << row(method.multipliers()).c_str() << endl;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote("activeSetSQP on analytic problems with known optima");
    argList::addOption("problem", "name", "run this problem only");
    argList::addOption
    (
        "coeffs",
        "entries",
        "the method's coefficients, e.g. 'etaHessian 0.8;'"
    );
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    IOstream::defaultPrecision(17);
    const dictionary coeffs
    (
        IStringStream(args.getOrDefault<string>("coeffs", ""))()
    );

    for (const problem& p : problems())
    {
        if (args.found("problem") && args.get<word>("problem") != p.name)
        {
            continue;
        }

        // A fresh time: no updateMethodDict to restart from
        ++runTime;
        autoPtr<updateMethod> method(newMethod(mesh, coeffs));
        scalarField x(p.start);
        for (label k = 0; k < p.iterations; ++k)
        {
            ++runTime;
            cycle(refCast<activeSetSQP>(method()), p, x, k, p.name);
        }
        printResult(refCast<activeSetSQP>(method()), p, x, p.name);

        // The same run, written after three cycles and continued by a new
        // method reading <time>/uniform/updateMethodDict
        if (p.name == "disk2Active" || p.name == "rosenbrockDisk")
        {
            const string name(p.name + ":restarted");
            ++runTime;
            method = newMethod(mesh, coeffs);
            x = p.start;
            for (label k = 0; k < p.iterations; ++k)
            {
                ++runTime;
                if (k == 3)
                {
                    method->write();
                    method = newMethod(mesh, coeffs);
                }
                cycle(refCast<activeSetSQP>(method()), p, x, k, name);
            }
            printResult(refCast<activeSetSQP>(method()), p, x, name);
        }
    }

    Info<< "End" << endl;
    return 0;
}


// ************************************************************************* //
