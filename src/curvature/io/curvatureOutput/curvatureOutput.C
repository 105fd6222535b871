/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureOutput.H"
#include "OFstream.H"
#include "foamVtkSurfaceWriter.H"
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


//- The selected quantities at points (or faces) as VTK arrays of the
//  merged surface (writer on the master only)
static void writeVtkArrays
(
    vtk::surfaceWriter* writer,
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
            if (writer)
            {
                writer->write(q.shortName, values());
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
            if (writer)
            {
                writer->write(q.shortName, values());
            }
        }
    }
}


//- Write the (merged) surface with the selected quantities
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
    autoPtr<vtk::surfaceWriter> writer;
    if (Pstream::master())
    {
        writer.reset
        (
            new vtk::surfaceWriter
            (
                points,
                faces,
                vtk::formatType::INLINE_ASCII,
                file.lessExt(),
                false
            )
        );
        writer->writeGeometry();
    }

    const curvatureQuantity::selection pointQuantities
    (
        curvatureQuantity::at(curvatureQuantity::location::point, quantities)
    );

    // VTK wants the cell data first
    if (writer)
    {
        writer->beginCellData(quantities.size() - pointQuantities.size());
    }
    writeVtkArrays
    (
        writer.get(), constraint, quantities, false, uniquePoints,
        globalPoints, globalFaces
    );
    if (writer)
    {
        writer->beginPointData(pointQuantities.size());
    }
    writeVtkArrays
    (
        writer.get(), constraint, quantities, true, uniquePoints,
        globalPoints, globalFaces
    );
    if (writer)
    {
        writer->close();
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
