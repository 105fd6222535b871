/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureQuantity.H"
#include "curvatureConstraint.H"
#include "HashSet.H"
#include "curvatureEntries.H"
#include <sstream>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

template<class Int>
static tmp<scalarField> asScalars(const UList<Int>& values)
{
    auto tresult = tmp<scalarField>::New(values.size());
    scalarField& result = tresult.ref();
    forAll(values, i)
    {
        result[i] = scalar(values[i]);
    }
    return tresult;
}

static tmp<scalarField> view(const scalarField& values)
{
    return tmp<scalarField>(values);
}

static const curvatureEstimator::pointDiagnostics& diagnosticsOf
(
    const curvatureConstraint& c
)
{
    return c.estimator().diagnostics();
}

//- The quantities of the table (or of a selection) for which the
//  predicate holds, in order
template<class Predicate, class Quantities>
static curvatureQuantity::selection selectIf
(
    const Predicate& wanted,
    const Quantities& quantities
)
{
    curvatureQuantity::selection result(quantities.size());
    label n = 0;
    for (const curvatureQuantity& q : quantities)
    {
        if (wanted(q))
        {
            result.set(n++, &q);
        }
    }
    result.resize(n);
    return result;
}

} // End namespace Foam


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

const Foam::UList<Foam::curvatureQuantity>& Foam::curvatureQuantity::table()
{
    typedef curvatureConstraint C;
    const location face = location::face;
    const location point = location::point;
    // Powers of length of the dimensions
    const label perLength = -1;
    const label perArea = -2;
    const label dimless = 0;
    const label area = 2;
    const label length = 1;
    // dC/dx of a constraint of dimensions 1/m^2, and per area
    const label perVolume = -3;
    const label perLength5 = -5;

    static const List<curvatureQuantity> quantities
    ({
        {
            "H", "H", face, perLength, true, false,
            "mean curvature, mean of the face's included points",
            [](const C& c)
            {
                return view(c.nodalFaceValues(C::nodalField::H));
            },
            nullptr,
            false, nullptr, false
        },
        {
            "K", "K", face, perArea, true, false, "Gauss curvature",
            [](const C& c)
            {
                return view(c.nodalFaceValues(C::nodalField::K));
            },
            nullptr,
            false, nullptr, false
        },
        {
            "k1", "k1", face, perLength, true, false,
            "larger principal curvature",
            [](const C& c)
            {
                return view(c.nodalFaceValues(C::nodalField::k1));
            },
            nullptr,
            false, nullptr, false
        },
        {
            "k2", "k2", face, perLength, true, false,
            "smaller principal curvature",
            [](const C& c)
            {
                return view(c.nodalFaceValues(C::nodalField::k2));
            },
            nullptr,
            false, nullptr, false
        },
        {
            "totalCurvature", "totalCurvature", face, perArea, true, false,
            "k1^2 + k2^2",
            [](const C& c) { return view(c.faceTotalCurvature()); },
            nullptr,
            false, nullptr, false
        },
        {
            "normalisedTotalCurvature", "normalisedTotalCurvature", face,
            perArea, true, false,
            "total curvature times S_f/sum(S_f) (eq. 6.1)",
            [](const C& c) { return view(c.normalisedTotalCurvature()); },
            nullptr,
            false, nullptr, false
        },
        {
            "flags", "flags", face, dimless, true, false,
            "bitwise or of the flags of the face's points",
            [](const C& c) { return asScalars(c.inclusion().faceFlags()); },
            nullptr,
            false, nullptr, false
        },
        {
            "included", "included", face, dimless, true, false,
            "1 where the face enters the constraint value",
            [](const C& c) { return asScalars(c.inclusion().faceIncluded()); },
            nullptr,
            false, nullptr, false
        },
        {
            "pointH", "H", point, perLength, true, true,
            "nodal mean curvature (eq. 2.38)",
            [](const C& c) { return view(c.pointFields().H); },
            nullptr,
            false, nullptr, false
        },
        {
            "pointK", "K", point, perArea, true, true,
            "nodal Gauss curvature (eq. 3.7)",
            [](const C& c) { return view(c.pointFields().K); },
            nullptr,
            false, nullptr, false
        },
        {
            "pointK1", "k1", point, perLength, true, true,
            "nodal larger principal curvature (eq. 5.5)",
            [](const C& c) { return view(c.pointFields().k1); },
            nullptr,
            false, nullptr, false
        },
        {
            "pointK2", "k2", point, perLength, true, true,
            "nodal smaller principal curvature (eq. 5.5)",
            [](const C& c) { return view(c.pointFields().k2); },
            nullptr,
            false, nullptr, false
        },
        {
            "pointTotalCurvature", "totalCurvature", point, perArea, true,
            true, "nodal k1^2 + k2^2 (eq. 5.7)",
            [](const C& c) { return view(c.pointFields().totalCurvature); },
            nullptr,
            false, nullptr, false
        },
        {
            "pointFlags", "flags", point, dimless, true, false,
            "nodal curvatureFlags bits",
            [](const C& c) { return asScalars(c.pointFields().flags); },
            nullptr,
            false, nullptr, false
        },
        {
            "pointIncluded", "included", point, dimless, false, false,
            "1 where the point enters the constraint value",
            [](const C& c) { return asScalars(c.inclusion().pointIncluded()); },
            nullptr,
            false, nullptr, false
        },
        {
            "pointArea", "area", point, area, false, false,
            "finite-volume area A_M of the point",
            [](const C& c) { return view(c.pointFields().area); },
            nullptr,
            false, nullptr, false
        },
        {
            "pointNormal", "normal", point, dimless, false, false,
            "unit node normal, out of the fluid",
            nullptr,
            [](const C& c)
            {
                return tmp<vectorField>(c.pointFields().normal);
            },
            false, nullptr, false
        },
        {
            "pointValence", "valence", point, dimless, false, false,
            "number of neighbours (all processors; lowValence <= 3)",
            [](const C& c)
            {
                return asScalars(c.surface().topology().valence());
            },
            nullptr,
            false, nullptr, false
        },
        {
            "pointFittedShare", "fittedShare", point, dimless, false, false,
            "share of a jet fit in the value: 0 cotangent, 1 fitted, w blended",
            [](const C& c) { return view(diagnosticsOf(c).fittedShare); },
            nullptr,
            false, nullptr, false
        },
        {
            "pointFitDegree", "fitDegree", point, dimless, false, false,
            "degree of the fit (weighted mean over degree auto's fits)",
            [](const C& c) { return view(diagnosticsOf(c).fitDegree); },
            nullptr,
            false, nullptr, false
        },
        {
            "pointFitRings", "fitRings", point, dimless, false, false,
            "largest ring of the fit (weighted mean under degree auto)",
            [](const C& c) { return view(diagnosticsOf(c).fitRings); },
            nullptr,
            false, nullptr, false
        },
        {
            "pointFitResidual", "fitResidual", point, length, false, false,
            "RMS height residual of the fit",
            [](const C& c) { return view(diagnosticsOf(c).fitResidual); },
            nullptr,
            false, nullptr, false
        },
        {
            "pointFitCondition", "fitCondition", point, dimless, false,
            false,
            "condition number of the fit's solve (the dominant one's)",
            [](const C& c) { return view(diagnosticsOf(c).fitCondition); },
            nullptr,
            false, nullptr, false
        },
        {
            "pointDirection1", "direction1", point, dimless, false, false,
            "unit principal direction of k1 (fitted, blended; else 0)",
            nullptr,
            [](const C& c)
            {
                return tmp<vectorField>(diagnosticsOf(c).direction1);
            },
            false, nullptr, false
        },
        {
            "pointDirection2", "direction2", point, dimless, false, false,
            "unit principal direction of k2 (fitted, blended; else 0)",
            nullptr,
            [](const C& c)
            {
                return tmp<vectorField>(diagnosticsOf(c).direction2);
            },
            false, nullptr, false
        },
        {
            "pointSensitivity", "dCdx", point, perVolume, false, false,
            "dC/dx of the constraint value (sensitivities)",
            nullptr,
            [](const C& c) { return tmp<vectorField>(c.pointGradient()); },
            true, "dCdx dCdy dCdz", false
        },
        {
            "normalSensitivity", "normalSensitivity", face, perLength5,
            false, false,
            "mean of the points' dC/dx . n/A_M (sensitivities)",
            [](const C& c) { return c.normalSensitivity(); },
            nullptr,
            true, nullptr, false
        },
        {
            "aboveLimit", "aboveLimit", face, dimless, false, false,
            "1 where the face is above kappa_max (physical bound)",
            [](const C& c) { return view(c.faceAboveLimit()); },
            nullptr,
            false, nullptr, true
        },
        {
            "pointAboveLimit", "aboveLimit", point, dimless, false, false,
            "1 where the point is above kappa_max (physical bound)",
            [](const C& c) { return view(c.pointAboveLimit()); },
            nullptr,
            false, nullptr, true
        },
    });

    return quantities;
}


Foam::wordList Foam::curvatureQuantity::names()
{
    const UList<curvatureQuantity>& quantities = table();
    wordList result(quantities.size());
    forAll(quantities, i)
    {
        result[i] = quantities[i].name;
    }
    return result;
}


Foam::curvatureQuantity::selection Foam::curvatureQuantity::defaults()
{
    return selectIf
    (
        [](const curvatureQuantity& q) { return q.writtenByDefault; },
        table()
    );
}


Foam::curvatureQuantity::selection Foam::curvatureQuantity::pointValuesOf
(
    const selection& quantities
)
{
    const UList<curvatureQuantity>& all = table();
    labelList wanted(all.size(), Zero);
    DynamicList<word> noPointValues;
    for (const curvatureQuantity& q : quantities)
    {
        bool found = false;
        forAll(all, i)
        {
            const curvatureQuantity& candidate = all[i];
            const bool samePoints = &candidate == &q;
            const bool facesShortName =
                !q.onPoints() && candidate.shortName == q.shortName;
            // The faces' normal sensitivity is the points' dC/dx, which
            // -sensitivities adds to every selection as well
            const bool facesSensitivity =
                !q.onPoints() && q.needsGradient && candidate.needsGradient;
            if
            (
                candidate.onPoints()
             && (samePoints || facesShortName || facesSensitivity)
            )
            {
                wanted[i] = 1;
                found = true;
            }
        }
        if (!found)
        {
            noPointValues.append(q.name);
        }
    }
    if (noPointValues.size())
    {
        wordList pointNames;
        for (const curvatureQuantity& q : all)
        {
            if (q.onPoints())
            {
                pointNames.append(q.name);
            }
        }
        FatalErrorInFunction
            << "The fields " << flatOutput(noPointValues) << " have no point"
            << " values for a table of points (csv)" << nl
            << "Valid point quantities (H stands for pointH, and so on): "
            << flatOutput(pointNames) << exit(FatalError);
    }
    return selectIf
    (
        [&](const curvatureQuantity& q) { return wanted[&q - all.cdata()]; },
        all
    );
}


Foam::curvatureQuantity::selection Foam::curvatureQuantity::at
(
    const location where,
    const selection& quantities
)
{
    return selectIf
    (
        [where](const curvatureQuantity& q) { return q.where == where; },
        quantities
    );
}


Foam::curvatureQuantity::selection
Foam::curvatureQuantity::statisticsQuantities()
{
    return selectIf
    (
        [](const curvatureQuantity& q) { return q.statistics; },
        table()
    );
}


bool Foam::curvatureQuantity::select
(
    const wordList& names,
    selection& result,
    word& badName
)
{
    const wordList valid(curvatureQuantity::names());
    for (const word& name : names)
    {
        if (!valid.found(name))
        {
            badName = name;
            return false;
        }
    }

    const wordHashSet wanted(names);
    result = selectIf
    (
        [&wanted](const curvatureQuantity& q) { return wanted.found(q.name); },
        table()
    );
    return true;
}


Foam::curvatureQuantity::selection Foam::curvatureQuantity::select
(
    const dictionary& dict,
    const word& keyword
)
{
    wordList names;
    if (!dict.readIfPresent(keyword, names))
    {
        for (const curvatureQuantity& q : defaults())
        {
            names.append(q.name);
        }
    }

    selection result;
    word badName;
    const bool sensitivities =
        curvatureEntries::getSwitch(dict, "sensitivities", false);
    const bool limit = curvatureBound::physicalIn(dict);
    for (const curvatureQuantity& q : table())
    {
        if
        (
            ((sensitivities && q.needsGradient) || (limit && q.needsLimit))
         && !names.found(q.name)
        )
        {
            names.append(q.name);
        }
    }
    if (!select(names, result, badName))
    {
        FatalIOErrorInFunction(dict)
            << "Unknown quantity " << badName << " in the " << keyword
            << " entry" << nl << "Valid quantities:" << nl;
        for (const curvatureQuantity& q : table())
        {
            FatalIOError
                << "    " << q.name << ": " << q.description
                << (q.writtenByDefault ? " (default)" : "") << nl;
        }
        FatalIOError << exit(FatalIOError);
    }
    for (const curvatureQuantity& q : result)
    {
        if (q.needsGradient && !sensitivities)
        {
            FatalIOErrorInFunction(dict)
                << "The quantity " << q.name << " in the " << keyword
                << " entry comes from the reverse sweep: set"
                << " 'sensitivities yes' (option -sensitivities)"
                << exit(FatalIOError);
        }
        if (q.needsLimit && !limit)
        {
            FatalIOErrorInFunction(dict)
                << "The quantity " << q.name << " in the " << keyword
                << " entry marks the wall above a physical bound: give"
                << " minRadius or maxTotalCurvature (options -minRadius,"
                << " -maxTotalCurvature)" << exit(FatalIOError);
        }
    }
    return result;
}


Foam::wordList Foam::curvatureQuantity::columnNames() const
{
    if (!isVector())
    {
        return wordList({shortName});
    }
    if (componentNames)
    {
        wordList names;
        std::istringstream is(componentNames);
        std::string name;
        while (is >> name)
        {
            names.append(word(name));
        }
        return names;
    }
    return wordList({shortName + "_x", shortName + "_y", shortName + "_z"});
}

// ************************************************************************* //
