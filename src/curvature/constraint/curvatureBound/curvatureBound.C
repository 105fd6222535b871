/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureBound.H"
#include "curvatureAggregate.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::wordList Foam::curvatureBound::keywords
({
    "bound", "relativeBound", "maxTotalCurvature", "minRadius",
    "biasCorrection"
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureBound::curvatureBound()
:
    kind_(kind::none),
    keyword_(),
    entry_(0),
    limit_(0),
    maxRatio_(true),
    initialValue_(-1),
    value_(0)
{}


Foam::curvatureBound::curvatureBound
(
    const dictionary& dict,
    const curvatureAggregate& aggregate
)
:
    curvatureBound()
{
    const wordList kinds(SubList<word>(keywords, 4));
    wordList given;
    for (const word& k : kinds)
    {
        if (dict.found(k, keyType::LITERAL))
        {
            given.append(k);
        }
    }
    if (given.size() > 1)
    {
        FatalIOErrorInFunction(dict)
            << "The curvature constraint takes one bound, not "
            << flatOutput(given) << nl
            << "Give one of " << flatOutput(kinds) << exit(FatalIOError);
    }

    const bool corrected = dict.found("biasCorrection", keyType::LITERAL);
    if (given.empty())
    {
        if (corrected)
        {
            FatalIOErrorInFunction(dict)
                << "biasCorrection applies to the physical bounds"
                << " maxTotalCurvature and minRadius, and none is given"
                << exit(FatalIOError);
        }
        return;
    }

    keyword_ = given.first();
    entry_ = dict.get<scalar>(keyword_);
    kind_ =
        keyword_ == "bound" ? kind::fixed
      : keyword_ == "relativeBound" ? kind::relative
      : kind::physical;
    // Every aggregate is >= 0: no wall meets a negative bound (bound 0 is
    // the objective J = C - b of adjointOptimisationFoam without a bound)
    if (kind_ == kind::fixed && (!(entry_ >= 0) || !std::isfinite(entry_)))
    {
        FatalIOErrorInFunction(dict)
            << keyword_ << ' ' << entry_ << " must be a finite number >= 0"
            << " (every aggregate is >= 0)" << exit(FatalIOError);
    }
    if (kind_ != kind::fixed && (!(entry_ > 0) || !std::isfinite(entry_)))
    {
        FatalIOErrorInFunction(dict)
            << keyword_ << ' ' << entry_ << " must be a finite number > 0"
            << exit(FatalIOError);
    }
    if (kind_ == kind::physical)
    {
        limit_ = keyword_ == "minRadius" ? 1/sqr(entry_) : entry_;
    }

    const wordList corrections({"maxRatio", "none"});
    const word correction
    (
        dict.getOrDefault<word>("biasCorrection", corrections.first())
    );
    if (!corrections.found(correction))
    {
        FatalIOErrorInFunction(dict)
            << "Unknown biasCorrection " << correction << nl
            << "Valid: " << flatOutput(corrections) << exit(FatalIOError);
    }
    maxRatio_ = correction == "maxRatio";
    if (corrected && kind_ != kind::physical)
    {
        FatalIOErrorInFunction(dict)
            << "biasCorrection applies to the physical bounds"
            << " maxTotalCurvature and minRadius, not to " << keyword_
            << exit(FatalIOError);
    }
    if (kind_ == kind::physical && !maxRatio_ && !aggregate.inCurvatureUnits())
    {
        FatalIOErrorInFunction(dict)
            << "The aggregate " << aggregate.type()
            << " is not a curvature: a bound " << keyword_
            << " needs biasCorrection maxRatio (or the aggregates mean,"
            << " pointMean, KS)" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::curvatureBound::physicalIn(const dictionary& dict)
{
    return
        dict.found("maxTotalCurvature", keyType::LITERAL)
     || dict.found("minRadius", keyType::LITERAL);
}


Foam::scalar Foam::curvatureBound::update
(
    const scalar value,
    const scalar maximum
)
{
    switch (kind_)
    {
        case kind::none:
        {
            value_ = 0;
            break;
        }
        case kind::fixed:
        {
            value_ = entry_;
            break;
        }
        case kind::relative:
        {
            if (initialValue_ < 0)
            {
                initialValue_ = value;
            }
            value_ = entry_*initialValue_;
            break;
        }
        case kind::physical:
        {
            value_ = maxRatio_ && maximum > 0 ? limit_*value/maximum : limit_;
            break;
        }
    }
    return value_;
}


Foam::string Foam::curvatureBound::description() const
{
    if (!given())
    {
        return "none";
    }
    OStringStream os;
    os  << keyword_ << ' ' << entry_;
    if (kind_ == kind::relative)
    {
        os  << " (of the first value)";
    }
    else if (kind_ == kind::physical)
    {
        os  << " (kappa_max " << limit_
            << (maxRatio_ ? ", scaled by C/M" : ", the aggregate's bound")
            << ')';
    }
    return os.str();
}

// ************************************************************************* //
