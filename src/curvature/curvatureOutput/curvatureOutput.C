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

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::curvatureOutput::writeCsv
(
    const fileName& file,
    const pointField& points,
    const curvatureFields& fields
)
{
    OFstream os(file);
    if (!os.good())
    {
        FatalErrorInFunction
            << "Cannot open " << file << " for writing" << exit(FatalError);
    }
    os.precision(16);

    os  << "x,y,z";
    for (const word& name : curvatureFields::quantityNames())
    {
        os  << ',' << name;
    }
    os  << nl;

    forAll(points, pointi)
    {
        const point& p = points[pointi];
        os  << p.x() << ',' << p.y() << ',' << p.z();
        for (const word& name : curvatureFields::quantityNames())
        {
            os  << ',' << fields.quantity(name)[pointi];
        }
        os  << nl;
    }
}


void Foam::curvatureOutput::writeVtk
(
    const fileName& file,
    const pointField& points,
    const faceList& faces,
    const curvatureConstraint& constraint
)
{
    const curvatureFields& fields = constraint.pointFields();
    const wordList& names = curvatureFields::quantityNames();

    vtk::surfaceWriter writer
    (
        points,
        faces,
        vtk::formatType::INLINE_ASCII,
        file.lessExt(),
        false
    );
    writer.writeGeometry();

    writer.beginCellData(names.size() + 2);
    for (const word& name : names)
    {
        writer.write(name, constraint.faceField(name));
    }
    writer.write
    (
        "normalisedTotalCurvature",
        constraint.normalisedTotalCurvature()
    );
    labelList faceIncluded(faces.size());
    forAll(faceIncluded, facei)
    {
        faceIncluded[facei] = constraint.faceIncluded()[facei];
    }
    writer.write("included", faceIncluded);

    writer.beginPointData(names.size() + 2);
    for (const word& name : names)
    {
        writer.write(name, fields.quantity(name));
    }
    writer.write("area", fields.area);
    writer.write("flags", fields.flags);

    writer.close();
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
    for (const word& name : curvatureFields::quantityNames())
    {
        const curvatureConstraint::statistics s =
            constraint.pointStatistics(name);
        os  << setw(16) << name << setw(16) << s[0]
            << setw(16) << s[1] << setw(16) << s[2] << nl;
    }

    os  << nl << "Constraint value (p-norm, p = " << constraint.p()
        << ", over "
        << curvatureConstraint::aggregateTypeNames[constraint.aggregate()]
        << "): " << setprecision(12) << constraint.value() << nl;

    os  << nl << "Flagged points:";
    const labelList& counts = constraint.flagCounts();
    forAll(counts, bit)
    {
        os  << ' ' << curvatureFlags::names()[bit] << ' ' << counts[bit];
    }
    os  << nl;
}

// ************************************************************************* //
