/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureOutput.H"
#include "curvatureFlags.H"
#include "OFstream.H"
#include "foamVtkSurfaceWriter.H"
#include "IOmanip.H"
#include <sstream>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- The selected quantities at points (or faces) as VTK arrays
static void writeVtkArrays
(
    vtk::surfaceWriter& writer,
    const curvatureConstraint& constraint,
    const curvatureQuantity::selection& quantities,
    const bool onPoints
)
{
    for (const curvatureQuantity& q : quantities)
    {
        if (q.onPoints() != onPoints)
        {
            continue;
        }
        if (q.isVector())
        {
            writer.write(q.shortName, q.vectorValues(constraint)());
        }
        else
        {
            writer.write(q.shortName, q.scalarValues(constraint)());
        }
    }
}

} // End namespace Foam


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::curvatureOutput::writeCsv
(
    const fileName& file,
    const pointField& points,
    const curvatureConstraint& constraint,
    const curvatureQuantity::selection& quantities
)
{
    OFstream os(file);
    if (!os.good())
    {
        FatalErrorInFunction
            << "Cannot open " << file << " for writing" << exit(FatalError);
    }
    os.precision(17);

    const curvatureQuantity::selection pointQuantities
    (
        curvatureQuantity::at(curvatureQuantity::location::point, quantities)
    );

    os  << "x,y,z";
    PtrList<scalarField> scalarColumns(pointQuantities.size());
    PtrList<vectorField> vectorColumns(pointQuantities.size());
    forAll(pointQuantities, i)
    {
        const curvatureQuantity& q = pointQuantities[i];
        if (q.isVector())
        {
            vectorColumns.set(i, q.vectorValues(constraint).ptr());
        }
        else
        {
            scalarColumns.set(i, q.scalarValues(constraint).ptr());
        }
        for (const word& column : q.columnNames())
        {
            os  << ',' << column;
        }
    }
    os  << nl;

    forAll(points, pointi)
    {
        const point& p = points[pointi];
        os  << p.x() << ',' << p.y() << ',' << p.z();
        forAll(pointQuantities, i)
        {
            if (vectorColumns.set(i))
            {
                const vector& v = vectorColumns[i][pointi];
                os  << ',' << v.x() << ',' << v.y() << ',' << v.z();
            }
            else
            {
                os  << ',' << scalarColumns[i][pointi];
            }
        }
        os  << nl;
    }
}


void Foam::curvatureOutput::writeVtk
(
    const fileName& file,
    const pointField& points,
    const faceList& faces,
    const curvatureConstraint& constraint,
    const curvatureQuantity::selection& quantities
)
{
    vtk::surfaceWriter writer
    (
        points,
        faces,
        vtk::formatType::INLINE_ASCII,
        file.lessExt(),
        false
    );
    writer.writeGeometry();

    const curvatureQuantity::selection pointQuantities
    (
        curvatureQuantity::at(curvatureQuantity::location::point, quantities)
    );

    // VTK wants the cell data first
    writer.beginCellData(quantities.size() - pointQuantities.size());
    writeVtkArrays(writer, constraint, quantities, false);
    writer.beginPointData(pointQuantities.size());
    writeVtkArrays(writer, constraint, quantities, true);

    writer.close();
}


Foam::string Foam::curvatureOutput::exact(const scalar value)
{
    std::ostringstream os;
    os.precision(17);
    os  << value;
    return os.str();
}


Foam::string Foam::curvatureOutput::exclusionReasons
(
    const curvatureConstraint& constraint
)
{
    const labelList& counts = constraint.flagCounts();
    const label excludedMask = constraint.excludedMask();
    std::ostringstream os;
    forAll(counts, flagi)
    {
        if (counts[flagi] && (excludedMask & (1 << flagi)))
        {
            os  << ' ' << curvatureFlags::names()[flagi] << ' '
                << counts[flagi];
        }
    }
    return os.str();
}


void Foam::curvatureOutput::printSummary
(
    Ostream& os,
    const surfaceTopology& topology,
    const curvatureConstraint& constraint
)
{
    os  << "Surface: " << topology.nPoints() << " points, "
        << topology.nFaces() << " faces ("
        << topology.nTriangleFaces() << " triangles, "
        << topology.nQuadFaces() << " quadrilaterals, "
        << topology.nPolygonFaces() << " other polygons)" << nl
        << "Polygons: "
        << surfaceTopology::polygonTreatmentNames[topology.polygons()]
        << " (" << topology.weightedFaces().size() << " shape-weighted, "
        << topology.nVirtualPoints() << " with a virtual centre)" << nl
        << "Estimator: " << constraint.estimator().description() << nl
        << "Included: " << constraint.nIncludedPoints() << " points, "
        << constraint.nIncludedFaces() << " faces" << nl << nl;

    os  << setw(16) << "quantity" << setw(16) << "min"
        << setw(16) << "max" << setw(16) << "mean" << nl;
    for (const curvatureQuantity& q : curvatureQuantity::statisticsQuantities())
    {
        const curvatureConstraint::statistics s =
            constraint.pointStatistics(q.scalarValues(constraint)());
        os  << setw(16) << q.shortName << setw(16) << s[0]
            << setw(16) << s[1] << setw(16) << s[2] << nl;
    }

    os  << nl << "Constraint value ("
        << constraint.aggregate().description().c_str()
        << "): " << exact(constraint.value()).c_str() << nl;

    // As the function object warns: most points out, or every one
    const label nOut = topology.nPoints() - constraint.nIncludedPoints();
    if (10*nOut > topology.nPoints() || !constraint.nIncludedPoints())
    {
        os  << nl << "Warning: " << nOut << " of " << topology.nPoints()
            << " points are out of the constraint value (flagged points:"
            << exclusionReasons(constraint).c_str() << ")" << nl;
    }

    os  << nl << "Flagged points:";
    const labelList& counts = constraint.flagCounts();
    forAll(counts, bit)
    {
        os  << ' ' << curvatureFlags::names()[bit] << ' ' << counts[bit];
    }
    os  << nl;
}

// ************************************************************************* //
