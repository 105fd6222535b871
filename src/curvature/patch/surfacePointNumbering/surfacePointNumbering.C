/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "surfacePointNumbering.H"
#include "patchPointSynchroniser.H"
#include "vectorTensorTransform.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- A copy's global number (-1: not known) and the map from its owner's
//  frame to the frame it is held in: x = R x_owner + t
typedef FixedList<scalar, 13> ownerRow;

static ownerRow ownerRowOf(const label globalId)
{
    ownerRow row(scalar(0));
    row[0] = globalId;
    const tensor& I = tensor::I;
    for (direction c = 0; c < tensor::nComponents; ++c)
    {
        row[1 + c] = I[c];
    }
    return row;
}

static tensor rowRotation(const ownerRow& row)
{
    tensor R;
    for (direction c = 0; c < tensor::nComponents; ++c)
    {
        R[c] = row[1 + c];
    }
    return R;
}

static vector rowTranslation(const ownerRow& row)
{
    return vector(row[10], row[11], row[12]);
}


//- The owner's row wins
struct ownerRowEq
{
    void operator()(ownerRow& x, const ownerRow& y) const
    {
        if (x[0] < 0 && y[0] >= 0)
        {
            x = y;
        }
    }
};


//- A coupling's transform composed with the rows' maps: forward, the
//  frame of the coupling's other side (as syncData carries positions)
struct ownerRowTransform
{
    void operator()
    (
        const vectorTensorTransform& vt,
        const bool forward,
        List<ownerRow>& rows
    ) const
    {
        const tensor Q(vt.hasR() ? vt.R() : tensor::I);
        for (ownerRow& row : rows)
        {
            const tensor R(rowRotation(row));
            const vector t(rowTranslation(row));
            tensor newR;
            vector newT;
            if (forward)
            {
                // x' = Q x + vt.t
                newR = Q & R;
                newT = (Q & t) + vt.t();
            }
            else
            {
                // x' = Q^T (x - vt.t)
                newR = Q.T() & R;
                newT = Q.T() & (t - vt.t());
            }
            for (direction c = 0; c < tensor::nComponents; ++c)
            {
                row[1 + c] = newR[c];
            }
            row[10] = newT.x();
            row[11] = newT.y();
            row[12] = newT.z();
        }
    }
};

} // End namespace Foam


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::surfacePointNumbering::surfacePointNumbering(const label nPoints)
:
    owned_(nPoints),
    globalIds_(identity(nPoints)),
    ownedPoints_(identity(nPoints))
{}


Foam::surfacePointNumbering::surfacePointNumbering
(
    const patchPointSynchroniser& synchroniser
)
{
    const boolList& counted = synchroniser.counted();
    const label nPoints = counted.size();

    DynamicList<label> ownedPoints(nPoints);
    forAll(counted, pointi)
    {
        if (counted[pointi])
        {
            ownedPoints.append(pointi);
        }
    }
    ownedPoints_.transfer(ownedPoints);
    owned_ = globalIndex(ownedPoints_.size());

    shared_.setSize(nPoints, false);
    for (const label pointi : synchroniser.coupledPoints())
    {
        shared_[pointi] = true;
    }
    // The two sides of a matched cyclicAMI seam are copies of one point
    for (const label pointi : synchroniser.seams().items(false).local)
    {
        shared_[pointi] = true;
    }

    List<ownerRow> rows(nPoints, ownerRowOf(-1));
    forAll(ownedPoints_, i)
    {
        rows[ownedPoints_[i]] = ownerRowOf(owned_.toGlobal(i));
    }
    synchroniser.combineTransformedCopies
    (
        rows, ownerRowEq(), ownerRowTransform(), ownerRowOf(-1)
    );

    globalIds_.setSize(nPoints);
    transformed_.setSize(nPoints, false);
    bool anyTransformed = false;
    forAll(rows, pointi)
    {
        globalIds_[pointi] = label(rows[pointi][0]);
        if (globalIds_[pointi] < 0)
        {
            FatalErrorInFunction
                << "Surface point " << pointi << " has no owner"
                << abort(FatalError);
        }

        // A map there and back through a rotation is the identity to
        // round-off only: a real coupling transform is far from it
        const tensor R(rowRotation(rows[pointi]));
        const vector t(rowTranslation(rows[pointi]));
        transformed_[pointi] =
            !counted[pointi]
         && (cmptMax(cmptMag(R - tensor::I)) > 1e-12 || mag(t) > 1e-12);
        anyTransformed = anyTransformed || transformed_[pointi];
    }
    if (!anyTransformed)
    {
        transformed_.clear();
        return;
    }
    rotations_.setSize(nPoints, tensor::I);
    translations_.setSize(nPoints, Zero);
    forAll(rows, pointi)
    {
        if (transformed_[pointi])
        {
            rotations_[pointi] = rowRotation(rows[pointi]);
            translations_[pointi] = rowTranslation(rows[pointi]);
        }
    }
}

// ************************************************************************* //
