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
    Foam::benchmarkRuns

Description
    What the drivers of the performance benchmark (Benchmark-performance,
    Benchmark-functionObject) share: the median wall-clock time of repeated
    runs (in parallel the slowest processor's time of each run), the
    process's memory from /proc/self/status, and the one JSON line a driver
    prints (tests/benchmarks/performance/run.py reads it).

    A run is timed after one untimed warm-up run (the first evaluation
    sizes its fields, as the first time step of a solver does), and runs
    are repeated until there are at least minRepeat of them and they took
    minSeconds together, or maxRepeat were made.

    Profiling: where the environment variable BENCHMARK_PERF_CONTROL names
    the control fifo of "perf record --control fifo:<file> -D -1", the
    timed runs alone are recorded ("enable" is written to it after the
    warm-up, "disable" after the last run): tests/benchmarks/performance/
    profile.py uses it.

SourceFiles
    benchmarkRuns.H

\*---------------------------------------------------------------------------*/

#ifndef benchmarkRuns_H
#define benchmarkRuns_H

#include "scalar.H"
#include "label.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace benchmarkRuns
{

//- How often a step is run
struct repeatPolicy
{
    label minRepeat = 5;
    label maxRepeat = 51;
    scalar minSeconds = 1;
};


//- Write a command to perf's control fifo, if there is one
inline void perfControl(const char* command)
{
    const char* fifo = std::getenv("BENCHMARK_PERF_CONTROL");
    if (fifo && *fifo)
    {
        std::ofstream control(fifo);
        control << command << std::endl;
    }
}


//- The median seconds of timed(), each run after an untimed before();
//  nRuns is set to the number of timed runs.  In parallel every processor
//  takes part in each run and the slowest one's time counts.  profiled:
//  whether perf records these runs (a program timing two things records
//  one of them)
inline scalar medianSeconds
(
    const repeatPolicy& policy,
    const std::function<void()>& before,
    const std::function<void()>& timed,
    label& nRuns,
    const bool profiled = true
)
{
    const auto once = [&]()
    {
        before();
        // Every processor starts together
        returnReduce(label(1), sumOp<label>());
        const auto start = std::chrono::steady_clock::now();
        timed();
        const scalar seconds = std::chrono::duration<scalar>
        (
            std::chrono::steady_clock::now() - start
        ).count();
        return returnReduce(seconds, maxOp<scalar>());
    };

    once();
    if (profiled)
    {
        perfControl("enable");
    }
    std::vector<scalar> seconds;
    scalar total = 0;
    while
    (
        label(seconds.size()) < policy.minRepeat
     || (total < policy.minSeconds && label(seconds.size()) < policy.maxRepeat)
    )
    {
        seconds.push_back(once());
        total += seconds.back();
    }
    if (profiled)
    {
        perfControl("disable");
    }
    nRuns = seconds.size();
    std::sort(seconds.begin(), seconds.end());
    const std::size_t n = seconds.size();
    return n % 2 ? seconds[n/2] : 0.5*(seconds[n/2 - 1] + seconds[n/2]);
}


//- A size of /proc/self/status in bytes: "VmHWM" (the peak resident
//  memory of the process so far) or "VmRSS" (the resident memory now)
inline std::int64_t statusBytes(const std::string& key)
{
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
    {
        if (line.compare(0, key.size() + 1, key + ":") == 0)
        {
            std::istringstream kiloBytes(line.substr(key.size() + 1));
            std::int64_t kB = 0;
            kiloBytes >> kB;
            return 1024*kB;
        }
    }
    return -1;
}


//- One JSON object on one line, keys in the order added
class jsonRow
{
    std::ostringstream os_;
    bool empty_ = true;

    std::ostringstream& key(const std::string& name)
    {
        os_ << (empty_ ? "{" : ", ") << '"' << name << "\": ";
        empty_ = false;
        return os_;
    }

public:

    jsonRow() { os_.precision(17); }

    jsonRow& add(const std::string& name, const std::string& value)
    {
        std::ostringstream& os = key(name);
        os << '"';
        for (const char c : value)
        {
            if (c == '"' || c == '\\')
            {
                os << '\\' << c;
            }
            else if (static_cast<unsigned char>(c) < 0x20)
            {
                os << ' ';
            }
            else
            {
                os << c;
            }
        }
        os << '"';
        return *this;
    }

    jsonRow& add(const std::string& name, const char* value)
    {
        return add(name, std::string(value));
    }

    jsonRow& add(const std::string& name, const std::int64_t value)
    {
        key(name) << value;
        return *this;
    }

    jsonRow& add(const std::string& name, const int value)
    {
        return add(name, std::int64_t(value));
    }

    jsonRow& add(const std::string& name, const double value)
    {
        key(name) << value;
        return *this;
    }

    jsonRow& add(const std::string& name, const bool value)
    {
        key(name) << (value ? "true" : "false");
        return *this;
    }

    jsonRow& addNull(const std::string& name)
    {
        key(name) << "null";
        return *this;
    }

    std::string str() const { return os_.str() + (empty_ ? "{}" : "}"); }
};

} // End namespace benchmarkRuns
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
