/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureOutput.H"
#include "OFstream.H"
#include "PatchTools.H"
#include "globalIndex.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- The values of a quantity on the merged surface (on the master): face
//  values in processor order, point values at each processor's unique
//  points (uniquePoints, local indices)
template<class Type>
static tmp<Field<Type>> merged
(
    const Field<Type>& values,
    const bool onPoints,
    const labelList& uniquePoints,
    const globalIndex& globalPoints,
    const globalIndex& globalFaces
)
{
    if (!Pstream::parRun())
    {
        return tmp<Field<Type>>(new Field<Type>(values));
    }
    auto tresult = tmp<Field<Type>>::New();
    if (onPoints)
    {
        globalPoints.gather
        (
            Field<Type>(UIndirectList<Type>(values, uniquePoints)),
            tresult.ref()
        );
    }
    else
    {
        globalFaces.gather(values, tresult.ref());
    }
    return tresult;
}


//- One VTK XML DataArray of scalars or vectors, ascii with all 17
//  significant digits (OpenFOAM's vtk::surfaceWriter stores Float32)
static void writeDataArray
(
    Ostream& os,
    const word& name,
    const scalarUList& values
)
{
    os  << "<DataArray type='Float64' Name='" << name.c_str()
        << "' NumberOfComponents='1' format='ascii'>" << nl;
    for (const scalar v : values)
    {
        os  << v << nl;
    }
    os  << "</DataArray>" << nl;
}


static void writeDataArray
(
    Ostream& os,
    const word& name,
    const vectorField& values
)
{
    os  << "<DataArray type='Float64' Name='" << name.c_str()
        << "' NumberOfComponents='3' format='ascii'>" << nl;
    for (const vector& v : values)
    {
        os  << v.x() << ' ' << v.y() << ' ' << v.z() << nl;
    }
    os  << "</DataArray>" << nl;
}


//- The selected quantities at points (or faces) as VTK arrays of the
//  merged surface (os on the master only)
static void writeVtkArrays
(
    Ostream* os,
    const curvatureConstraint& constraint,
    const curvatureQuantity::selection& quantities,
    const bool onPoints,
    const labelList& uniquePoints,
    const globalIndex& globalPoints,
    const globalIndex& globalFaces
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
            const tmp<vectorField> values
            (
                merged
                (
                    q.vectorValues(constraint)(), onPoints, uniquePoints,
                    globalPoints, globalFaces
                )
            );
            if (os)
            {
                writeDataArray(*os, q.shortName, values());
            }
        }
        else
        {
            const tmp<scalarField> values
            (
                merged
                (
                    q.scalarValues(constraint)(), onPoints, uniquePoints,
                    globalPoints, globalFaces
                )
            );
            if (os)
            {
                writeDataArray(*os, q.shortName, values());
            }
        }
    }
}


//- Write the (merged) surface with the selected quantities: VTK XML
//  PolyData, ascii, Float64 with 17 significant digits, so that the file
//  holds the numbers the csv and the fields hold
static void writeMergedVtk
(
    const fileName& file,
    const pointField& points,
    const faceList& faces,
    const curvatureConstraint& constraint,
    const curvatureQuantity::selection& quantities,
    const labelList& uniquePoints,
    const globalIndex& globalPoints,
    const globalIndex& globalFaces
)
{
    autoPtr<OFstream> osPtr;
    if (Pstream::master())
    {
        osPtr.reset(new OFstream(file.lessExt() + ".vtp"));
        if (!osPtr->good())
        {
            FatalErrorInFunction
                << "Cannot open " << osPtr->name() << " for writing"
                << exit(FatalError);
        }
        Ostream& os = *osPtr;
        os.precision(17);
        os  << "<?xml version='1.0'?>" << nl
            << "<VTKFile type='PolyData' version='1.0'"
            << " byte_order='LittleEndian' header_type='UInt64'>" << nl
            << "<PolyData>" << nl
            << "<Piece NumberOfPoints='" << points.size()
            << "' NumberOfPolys='" << faces.size() << "'>" << nl;
    }

    if (osPtr)
    {
        *osPtr << "<PointData>" << nl;
    }
    writeVtkArrays
    (
        osPtr.get(), constraint, quantities, true, uniquePoints,
        globalPoints, globalFaces
    );
    if (osPtr)
    {
        *osPtr << "</PointData>" << nl << "<CellData>" << nl;
    }
    writeVtkArrays
    (
        osPtr.get(), constraint, quantities, false, uniquePoints,
        globalPoints, globalFaces
    );
    if (!osPtr)
    {
        return;
    }

    Ostream& os = *osPtr;
    os  << "</CellData>" << nl << "<Points>" << nl;
    writeDataArray(os, "Points", points);
    os  << "</Points>" << nl << "<Polys>" << nl
        << "<DataArray type='Int64' Name='connectivity' format='ascii'>"
        << nl;
    for (const face& f : faces)
    {
        forAll(f, fp)
        {
            os  << (fp ? " " : "") << f[fp];
        }
        os  << nl;
    }
    os  << "</DataArray>" << nl
        << "<DataArray type='Int64' Name='offsets' format='ascii'>" << nl;
    label offset = 0;
    for (const face& f : faces)
    {
        offset += f.size();
        os  << offset << nl;
    }
    os  << "</DataArray>" << nl << "</Polys>" << nl
        << "</Piece>" << nl << "</PolyData>" << nl << "</VTKFile>" << nl;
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
    writeMergedVtk
    (
        file, points, faces, constraint, quantities, identity(points.size()),
        globalIndex(points.size()), globalIndex(faces.size())
    );
}


void Foam::curvatureOutput::writeVtk
(
    const fileName& file,
    const patchSurface& surface,
    const curvatureConstraint& constraint,
    const curvatureQuantity::selection& quantities
)
{
    if (!Pstream::parRun())
    {
        writeVtk
        (
            file, surface.points(), surface.faces(), constraint, quantities
        );
        return;
    }

    const indirectPrimitivePatch& patch = surface.patch();
    labelList pointToGlobal;
    labelList uniqueMeshPoints;
    autoPtr<globalIndex> globalPoints;
    autoPtr<globalIndex> globalFaces;
    faceList mergedFaces;
    pointField mergedPoints;
    PatchTools::gatherAndMerge
    (
        surface.mesh(),
        patch.localFaces(),
        patch.meshPoints(),
        patch.meshPointMap(),
        pointToGlobal,
        uniqueMeshPoints,
        globalPoints,
        globalFaces,
        mergedFaces,
        mergedPoints
    );

    labelList uniquePoints(uniqueMeshPoints.size());
    forAll(uniqueMeshPoints, i)
    {
        uniquePoints[i] = patch.meshPointMap()[uniqueMeshPoints[i]];
    }

    writeMergedVtk
    (
        file, mergedPoints, mergedFaces, constraint, quantities,
        uniquePoints, *globalPoints, *globalFaces
    );
}


// ************************************************************************* //
