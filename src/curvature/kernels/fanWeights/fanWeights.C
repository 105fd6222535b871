/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fanWeights.H"
#include "unitConversion.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

// The constants of the fan weights (see the header)
static const scalar q0 = 0.2;
static const scalar thetaLim = degToRad(100);
static const scalar dTheta = degToRad(10);
static const scalar epsilon = 1e-3;


//- The corners of a triangle in the scalar type Type
template<class Type>
static triple<triple<Type>> cornersOf
(
    const triFace& tri,
    const pointField& points
)
{
    return triple<triple<Type>>
    ({
        asTriple<Type>(points[tri[0]]),
        asTriple<Type>(points[tri[1]]),
        asTriple<Type>(points[tri[2]])
    });
}


//- The fans' omega_T = V_T (A_T + epsilon) of one face from its triangles'
//  factors; their sum returned
static scalar fanOmegas
(
    const labelListList& fans,
    const scalarList& validity,
    const scalarList& acuteness,
    const Map<label>& local,
    scalarList& omega
)
{
    omega.setSize(fans.size());
    scalar omegaSum = 0;
    forAll(fans, fani)
    {
        scalar V = 1;
        scalar A = 1;
        for (const label trii : fans[fani])
        {
            V *= validity[local[trii]];
            A *= acuteness[local[trii]];
        }
        omega[fani] = V*(A + epsilon);
        omegaSum += omega[fani];
    }
    return omegaSum;
}


//- The triangles of a face's fans, each once, and the index of each
//  triangle in that list
static labelList faceTriangles
(
    const labelListList& fans,
    Map<label>& localIndex
)
{
    DynamicList<label> triangles;
    localIndex.clear();
    for (const labelList& fan : fans)
    {
        for (const label trii : fan)
        {
            if (localIndex.insert(trii, triangles.size()))
            {
                triangles.append(trii);
            }
        }
    }
    return labelList(std::move(triangles));
}

} // End namespace Foam


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

template<class Type>
void Foam::curvatureKernels::fanFactors
(
    const triple<triple<Type>>& corners,
    const triple<Type>& unitFaceNormal,
    Type& validity,
    Type& acuteness
)
{
    const triangleShapeOf<Type> shape
    (
        triangleShapeOf<Type>::of(corners[0], corners[1], corners[2])
    );
    const Type perimeterSqr =
        shape.sqrEdge[0] + shape.sqrEdge[1] + shape.sqrEdge[2];
    const Type quality =
        valueOf(perimeterSqr) > 0
      ? Type(4*std::sqrt(3.0)*dot(shape.areaVector, unitFaceNormal)/perimeterSqr)
      : Type(0);

    // An invalid (zero-area) triangle removes its fans: its s(q/q0) is
    // below 1e-20 there anyway, so the step is not felt
    validity = isValid(shape) ? smoothStep(quality/q0) : Type(0);
    acuteness = smoothStep((thetaLim - shape.angle[shape.largestAngle()])/dTheta);
}


void Foam::curvatureKernels::fanWeights
(
    const surfaceTopology& topology,
    const surfaceGeometry& geometry,
    const pointField& points,
    scalarList& weights,
    boolList& withoutValidFan
)
{
    weights = topology.triangleWeights();
    withoutValidFan.setSize(weights.size());
    withoutValidFan = false;

    const triFaceList& triangles = topology.triangles();
    const labelList& weightedFaces = topology.weightedFaces();
    const List<labelListList>& faceFans = topology.faceFans();

    Map<label> local;
    forAll(weightedFaces, facei)
    {
        const labelListList& fans = faceFans[facei];
        const labelList faceTris(faceTriangles(fans, local));
        const triple<scalar> normal
        (
            asTriple(geometry.unitNormal(weightedFaces[facei]))
        );

        scalarList validity(faceTris.size());
        scalarList acuteness(faceTris.size());
        forAll(faceTris, i)
        {
            fanFactors
            (
                cornersOf<scalar>(triangles[faceTris[i]], points),
                normal,
                validity[i],
                acuteness[i]
            );
        }
        scalarList omega;
        const scalar omegaSum =
            fanOmegas(fans, validity, acuteness, local, omega);

        if (!(omegaSum > 0))
        {
            // No point sees the whole face: the fan average, flagged
            for (const label trii : faceTris)
            {
                withoutValidFan[trii] = true;
            }
            continue;
        }

        for (const label trii : faceTris)
        {
            weights[trii] = 0;
        }
        forAll(fans, fani)
        {
            for (const label trii : fans[fani])
            {
                weights[trii] += omega[fani]/omegaSum;
            }
        }
    }
}


void Foam::curvatureKernels::fanWeightsAdjoint
(
    const surfaceTopology& topology,
    const surfaceGeometry& geometry,
    const pointField& points,
    const scalarUList& dCdWeights,
    vectorField& dCdx
)
{
    const triFaceList& triangles = topology.triangles();
    const labelList& weightedFaces = topology.weightedFaces();
    const List<labelListList>& faceFans = topology.faceFans();

    Map<label> local;
    forAll(weightedFaces, facei)
    {
        const face& f = topology.conformingFaces()[weightedFaces[facei]];
        const labelListList& fans = faceFans[facei];
        const labelList faceTris(faceTriangles(fans, local));

        const vector normal(geometry.unitNormal(weightedFaces[facei]));
        triple<fanDual> seededNormal;
        for (label cmpt = 0; cmpt < 3; ++cmpt)
        {
            seededNormal[cmpt] = fanDual::variable(normal[cmpt], 9 + cmpt);
        }

        List<fanDual> validity(faceTris.size());
        List<fanDual> acuteness(faceTris.size());
        scalarList validityValues(faceTris.size());
        scalarList acutenessValues(faceTris.size());
        forAll(faceTris, i)
        {
            triple<triple<fanDual>> corners
            (
                cornersOf<fanDual>(triangles[faceTris[i]], points)
            );
            for (label corner = 0; corner < 3; ++corner)
            {
                for (label cmpt = 0; cmpt < 3; ++cmpt)
                {
                    corners[corner][cmpt].d[3*corner + cmpt] = 1;
                }
            }
            fanFactors(corners, seededNormal, validity[i], acuteness[i]);
            validityValues[i] = validity[i].v;
            acutenessValues[i] = acuteness[i].v;
        }

        scalarList omega;
        const scalar omegaSum =
            fanOmegas(fans, validityValues, acutenessValues, local, omega);
        if (!(omegaSum > 0))
        {
            // The fan average: constant weights
            continue;
        }

        // w_t = sum_{T with t} omega_T/Omega:
        // dw_t/domega_T = ([t in T] - w_t)/Omega
        scalar weightedSum = 0;
        forAll(fans, fani)
        {
            for (const label trii : fans[fani])
            {
                weightedSum += dCdWeights[trii]*omega[fani]/omegaSum;
            }
        }

        scalarList dCdValidity(faceTris.size(), Zero);
        scalarList dCdAcuteness(faceTris.size(), Zero);
        forAll(fans, fani)
        {
            const labelList& fan = fans[fani];
            scalar dCdOmega = -weightedSum;
            for (const label trii : fan)
            {
                dCdOmega += dCdWeights[trii];
            }
            dCdOmega /= omegaSum;

            // omega_T = V_T (A_T + epsilon), V and A products over the fan
            scalar A = 1;
            for (const label trii : fan)
            {
                A *= acutenessValues[local[trii]];
            }
            forAll(fan, k)
            {
                scalar otherV = 1;
                scalar otherA = 1;
                scalar V = 1;
                forAll(fan, m)
                {
                    const label i = local[fan[m]];
                    V *= validityValues[i];
                    if (m != k)
                    {
                        otherV *= validityValues[i];
                        otherA *= acutenessValues[i];
                    }
                }
                const label i = local[fan[k]];
                dCdValidity[i] += dCdOmega*otherV*(A + epsilon);
                dCdAcuteness[i] += dCdOmega*V*otherA;
            }
        }

        // Through the triangles' factors to their corners and to n_f
        vector dCdNormal(Zero);
        forAll(faceTris, i)
        {
            const triFace& tri = triangles[faceTris[i]];
            for (label input = 0; input < 12; ++input)
            {
                const scalar d =
                    dCdValidity[i]*validity[i].d[input]
                  + dCdAcuteness[i]*acuteness[i].d[input];
                if (input < 9)
                {
                    dCdx[tri[input/3]][input % 3] += d;
                }
                else
                {
                    dCdNormal[input - 9] += d;
                }
            }
        }

        // n_f = S_f/|S_f|
        surfaceGeometry::areaVectorAdjoint
        (
            f,
            points,
            unitVector::adjoint
            (
                geometry.areaVectors()[weightedFaces[facei]], dCdNormal
            ),
            dCdx
        );
    }
}


// The two scalar types of the kernels
template void Foam::curvatureKernels::fanFactors
(
    const triple<triple<scalar>>&, const triple<scalar>&, scalar&, scalar&
);
template void Foam::curvatureKernels::fanFactors
(
    const triple<triple<fanDual>>&, const triple<fanDual>&, fanDual&, fanDual&
);

// ************************************************************************* //
