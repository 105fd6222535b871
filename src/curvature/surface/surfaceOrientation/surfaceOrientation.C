/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "surfaceOrientation.H"
#include "EdgeMap.H"
#include "DynamicList.H"
#include "bitSet.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::surfaceOrientation::result Foam::surfaceOrientation::orient
(
    faceList& faces,
    const pointField& points
)
{
    // The faces on each edge, each face once
    EdgeMap<DynamicList<label>> edgeFaces(2*faces.size());
    forAll(faces, facei)
    {
        const face& f = faces[facei];
        forAll(f, fp)
        {
            const edge e(f[fp], f.nextLabel(fp));
            if (e.first() == e.second())
            {
                continue;
            }
            DynamicList<label>& onEdge = edgeFaces(e);
            if (!onEdge.found(facei))
            {
                onEdge.append(facei);
            }
        }
    }

    result r;
    bitSet visited(faces.size());
    bitSet flipped(faces.size());
    DynamicList<label> part;
    forAll(faces, first)
    {
        if (visited.test(first))
        {
            continue;
        }

        // Walk the part from its first face
        ++r.nParts;
        part.clear();
        part.append(first);
        visited.set(first);
        bool closed = true;
        for (label i = 0; i < part.size(); ++i)
        {
            const face& f = faces[part[i]];
            forAll(f, fp)
            {
                const edge e(f[fp], f.nextLabel(fp));
                if (e.first() == e.second())
                {
                    continue;
                }
                const DynamicList<label>& onEdge = edgeFaces[e];
                if (onEdge.size() != 2)
                {
                    // An edge of one face: the part is open
                    closed = closed && onEdge.size() > 1;
                    continue;
                }
                const label other =
                    onEdge[0] == part[i] ? onEdge[1] : onEdge[0];
                if (visited.test(other))
                {
                    continue;
                }
                // Consistent neighbours run along their edge in opposite
                // directions
                if (faces[other].edgeDirection(e) == f.edgeDirection(e))
                {
                    faces[other].flip();
                    flipped.flip(other);
                }
                visited.set(other);
                part.append(other);
            }
        }

        if (!closed)
        {
            continue;
        }
        ++r.nClosedParts;

        // Outward: a positive signed volume
        scalar volume = 0;
        for (const label facei : part)
        {
            volume +=
                faces[facei].centre(points) & faces[facei].areaNormal(points);
        }
        if (volume < 0)
        {
            for (const label facei : part)
            {
                faces[facei].flip();
                flipped.flip(facei);
            }
        }
    }

    r.nFlipped = flipped.count();
    return r;
}

// ************************************************************************* //
