/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    Benchmark-jetFit

Description
    libcurvature's jet fitting (jetFit, adaptiveJetFit) against CGAL's
    Monge_via_jet_fitting on the same neighbourhoods, side by side in one
    run: per degree (2-4) and ring (2, 3), the median over repeated rounds
    (CGAL, ours, ours with the gradient, one after the other in each round,
    each for at least 0.25 s) of the time per point, value only and (ours)
    value and gradient, and the errors of H and of k1^2 + k2^2 against the
    exact values that come with the neighbourhoods.  Not a test: it asserts nothing.  Run by
    tests/benchmarks/jetFit/run.py, which makes the neighbourhoods.

    Input (binary, native endianness): int32 number of points; per point
    int32 n, then 3 doubles orientation, 2 doubles exact H and K, n x 3
    doubles positions (centre first), n int32 rings.

    Output: one line per configuration and method:
        RESULT <degree> <ring> <method> usPerPoint <t> rmseTotal <e>
            maxTotal <e> rmseH <e> maxH <e> fitted <count>
    and per configuration the largest |H_ours - H_CGAL| (AGREE).

Usage
    Benchmark-jetFit -input <file> [-repeat 5] [-minSeconds 0.25]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "jetFit.H"
#include "adaptiveJetFit.H"
#include "pointField.H"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Monge_via_jet_fitting.h>

#include <chrono>
#include <algorithm>
#include <functional>
#include <fstream>

using namespace Foam;

typedef CGAL::Simple_cartesian<double> cgalKernel;
typedef CGAL::Monge_via_jet_fitting<cgalKernel> cgalMonge;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

struct neighbourhood
{
    vector orientation;
    scalar H;
    scalar K;
    pointField points;
    labelList rings;
};


static List<neighbourhood> readNeighbourhoods(const fileName& file)
{
    std::ifstream is(file, std::ios::binary);
    if (!is.good())
    {
        FatalErrorInFunction << "Cannot read " << file << exit(FatalError);
    }
    const auto read = [&is](void* data, const std::size_t bytes)
    {
        is.read(static_cast<char*>(data), bytes);
    };
    int32_t nPoints = 0;
    read(&nPoints, sizeof nPoints);
    List<neighbourhood> result(nPoints);
    for (neighbourhood& nb : result)
    {
        int32_t n = 0;
        read(&n, sizeof n);
        double header[5];
        read(header, sizeof header);
        nb.orientation = vector(header[0], header[1], header[2]);
        nb.H = header[3];
        nb.K = header[4];
        List<double> xyz(3*n);
        read(xyz.data(), 3*n*sizeof(double));
        List<int32_t> rings(n);
        read(rings.data(), n*sizeof(int32_t));
        nb.points.setSize(n);
        nb.rings.setSize(n);
        for (int32_t i = 0; i < n; ++i)
        {
            nb.points[i] = point(xyz[3*i], xyz[3*i + 1], xyz[3*i + 2]);
            nb.rings[i] = rings[i];
        }
    }
    if (!is.good())
    {
        FatalErrorInFunction << "Truncated " << file << exit(FatalError);
    }
    return result;
}


//- The median wall-clock time of each function over repeated rounds, the
//  functions run one after the other in every round (so that a change of
//  the machine's load affects them alike), each repeated within a round
//  for at least a quarter of a second (calibrated on a first call), so
//  that the short runs are not one time slice of a shared machine
static scalar minimumSeconds = 0.25;

static scalarList interleavedMedians
(
    const label repeat,
    const List<std::function<void()>>& functions
)
{
    const auto seconds = [](const std::function<void()>& f, const label n)
    {
        const auto start = std::chrono::steady_clock::now();
        for (label k = 0; k < n; ++k)
        {
            f();
        }
        return std::chrono::duration<scalar>
        (
            std::chrono::steady_clock::now() - start
        ).count()/n;
    };

    labelList inner(functions.size());
    forAll(functions, f)
    {
        inner[f] = max
        (
            1,
            label(::ceil(minimumSeconds/max(seconds(functions[f], 1), 1e-9)))
        );
    }

    List<scalarList> times(functions.size(), scalarList(repeat));
    for (label r = 0; r < repeat; ++r)
    {
        forAll(functions, f)
        {
            times[f][r] = seconds(functions[f], inner[f]);
        }
    }
    scalarList medians(functions.size());
    forAll(times, f)
    {
        std::sort(times[f].begin(), times[f].end());
        medians[f] = times[f][repeat/2];
    }
    return medians;
}


//- Errors of H and k1^2 + k2^2 over the points fitted
static void report
(
    const label degree,
    const label ring,
    const word& method,
    const scalar seconds,
    const List<neighbourhood>& data,
    const scalarList& H,
    const scalarList& total,
    const boolList& fitted
)
{
    scalar sumT = 0, maxT = 0, sumH = 0, maxH = 0;
    label count = 0;
    forAll(data, i)
    {
        if (!fitted[i])
        {
            continue;
        }
        const scalar eT = total[i] - (4*sqr(data[i].H) - 2*data[i].K);
        const scalar eH = H[i] - data[i].H;
        sumT += sqr(eT);
        sumH += sqr(eH);
        maxT = max(maxT, mag(eT));
        maxH = max(maxH, mag(eH));
        ++count;
    }
    Info<< "RESULT " << degree << ' ' << ring << ' ' << method
        << " usPerPoint " << 1e6*seconds/data.size()
        << " rmseTotal " << ::sqrt(sumT/max(count, 1))
        << " maxTotal " << maxT
        << " rmseH " << ::sqrt(sumH/max(count, 1))
        << " maxH " << maxH
        << " fitted " << count << nl;
}


int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::noBanner();
    argList::addOption("input", "file", "Neighbourhoods (from run.py)");
    argList::addOption("repeat", "label", "Repetitions, median taken (5)");
    argList::addOption
    (
        "minSeconds", "scalar", "Least time of a timed block (0.25)"
    );
    argList args(argc, argv);
    minimumSeconds = args.getOrDefault<scalar>("minSeconds", 0.25);

    const List<neighbourhood> data
    (
        readNeighbourhoods(args.get<fileName>("input"))
    );
    const label repeat = args.getOrDefault<label>("repeat", 5);
    const label nPoints = data.size();
    Info<< "POINTS " << nPoints << nl;

    for (const label ring : {2, 3})
    {
        // CGAL's input: the points of ring <= ring, centre first (made
        // outside the timed loops; ours selects them itself, inside)
        List<std::vector<cgalKernel::Point_3>> cgalPoints(nPoints);
        forAll(data, i)
        {
            forAll(data[i].points, j)
            {
                if (data[i].rings[j] <= ring)
                {
                    const point& p = data[i].points[j];
                    cgalPoints[i].emplace_back(p.x(), p.y(), p.z());
                }
            }
        }

        for (const label degree : {2, 3, 4})
        {
            const std::size_t needed = jetFit::nCoefficients(degree);

            // CGAL, value only
            scalarList cgalH(nPoints, Zero), cgalTotal(nPoints, Zero);
            boolList cgalFitted(nPoints, false);
            const auto cgalRun = [&]()
            {
                cgalMonge monge;
                forAll(data, i)
                {
                    if (cgalPoints[i].size() < needed)
                    {
                        continue;
                    }
                    cgalMonge::Monge_form form = monge
                    (
                        cgalPoints[i].begin(), cgalPoints[i].end(),
                        degree, degree
                    );
                    const vector& o = data[i].orientation;
                    form.comply_wrt_given_normal
                    (
                        cgalKernel::Vector_3(o.x(), o.y(), o.z())
                    );
                    const scalar k1 = form.principal_curvatures(0);
                    const scalar k2 = form.principal_curvatures(1);
                    cgalH[i] = 0.5*(k1 + k2);
                    cgalTotal[i] = k1*k1 + k2*k2;
                    cgalFitted[i] = true;
                }
            };

            // Ours, value only
            scalarList H(nPoints, Zero), total(nPoints, Zero);
            boolList fitted(nPoints, false);
            const auto valueRun = [&]()
            {
                jetFit fit;
                jetFitResult r;
                forAll(data, i)
                {
                    const neighbourhood& nb = data[i];
                    if
                    (
                        fit.build
                        (
                            nb.points, nb.rings, nb.orientation, ring, degree
                        )
                     && fit.solve(degree, r)
                    )
                    {
                        H[i] = r.H;
                        total[i] = sqr(r.k1) + sqr(r.k2);
                        fitted[i] = true;
                    }
                }
            };

            // Ours, value and dC/dx of C = H + K
            scalar gradientSum = 0;
            const auto gradientRun = [&]()
            {
                jetFit fit;
                jetFitResult r;
                List<vector> dCdx;
                forAll(data, i)
                {
                    const neighbourhood& nb = data[i];
                    if
                    (
                        fit.build
                        (
                            nb.points, nb.rings, nb.orientation, ring, degree
                        )
                     && fit.solve(degree, r)
                    )
                    {
                        dCdx.setSize(nb.points.size());
                        dCdx = Zero;
                        fit.adjoint(r, 1, 1, 0, nb.points, dCdx);
                        gradientSum += mag(dCdx[0]);
                    }
                }
            };

            const scalarList seconds
            (
                interleavedMedians(repeat, {cgalRun, valueRun, gradientRun})
            );
            report
            (
                degree, ring, "CGAL", seconds[0], data, cgalH, cgalTotal,
                cgalFitted
            );
            report(degree, ring, "jetFit", seconds[1], data, H, total, fitted);
            report
            (
                degree, ring, "jetFitGradient", seconds[2], data, H, total,
                fitted
            );

            scalar agree = 0;
            forAll(data, i)
            {
                if (fitted[i] && cgalFitted[i])
                {
                    agree = max(agree, mag(H[i] - cgalH[i]));
                }
            }
            Info<< "AGREE " << degree << ' ' << ring << " maxDifferenceH "
                << agree << " (gradient checksum " << gradientSum << ')'
                << nl;
        }
    }

    // The adaptive blend over every ring given (value, value and gradient)
    {
        scalarList H(nPoints, Zero), total(nPoints, Zero);
        boolList fitted(nPoints, false);
        const auto valueRun = [&]()
        {
            adaptiveJetFit adaptive;
            adaptiveJetFitResult r;
            forAll(data, i)
            {
                const neighbourhood& nb = data[i];
                if (adaptive.estimate(nb.points, nb.rings, nb.orientation, r))
                {
                    H[i] = r.fit.H;
                    total[i] = sqr(r.fit.k1) + sqr(r.fit.k2);
                    fitted[i] = true;
                }
            }
        };
        const auto gradientRun = [&]()
        {
            adaptiveJetFit adaptive;
            adaptiveJetFitResult r;
            List<vector> dCdx;
            forAll(data, i)
            {
                const neighbourhood& nb = data[i];
                if (adaptive.estimate(nb.points, nb.rings, nb.orientation, r))
                {
                    dCdx.setSize(nb.points.size());
                    dCdx = Zero;
                    adaptive.adjoint(1, 1, nb.points, dCdx);
                }
            }
        };
        const scalarList seconds
        (
            interleavedMedians(repeat, {valueRun, gradientRun})
        );
        report(0, 0, "adaptive", seconds[0], data, H, total, fitted);
        report
        (
            0, 0, "adaptiveGradient", seconds[1], data, H, total, fitted
        );
    }

    return 0;
}

// ************************************************************************* //
