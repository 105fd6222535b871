/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "PstreamBuffers.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
Foam::List<Foam::List<Type>> Foam::surfacePointNumbering::gatherAtOwners
(
    const UList<List<Type>>& pointItems
) const
{
    // Per other processor: the owned indices there and the lists for
    // them; the points owned here go straight to their lists
    List<DynamicList<Type>> gathered(ownedPoints_.size());
    List<DynamicList<label>> sendIndices(Pstream::nProcs());
    List<DynamicList<List<Type>>> sendItems(Pstream::nProcs());
    forAll(pointItems, pointi)
    {
        const label proci = owned_.whichProcID(globalIds_[pointi]);
        const label owned = owned_.toLocal(proci, globalIds_[pointi]);
        if (proci == Pstream::myProcNo())
        {
            if (gathered[owned].empty())
            {
                gathered[owned] = pointItems[pointi];
            }
            else
            {
                gathered[owned].append(pointItems[pointi]);
            }
        }
        else
        {
            sendIndices[proci].append(owned);
            sendItems[proci].append(pointItems[pointi]);
        }
    }

    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    forAll(sendIndices, proci)
    {
        if (sendIndices[proci].size())
        {
            UOPstream os(proci, buffers);
            os << sendIndices[proci] << sendItems[proci];
        }
    }
    labelList recvSizes;
    buffers.finishedSends(recvSizes);

    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (!recvSizes[proci])
        {
            continue;
        }
        UIPstream is(proci, buffers);
        labelList indices;
        List<List<Type>> items;
        is >> indices >> items;
        forAll(indices, i)
        {
            gathered[indices[i]].append(items[i]);
        }
    }

    List<List<Type>> result(gathered.size());
    forAll(gathered, i)
    {
        result[i].transfer(gathered[i]);
    }
    return result;
}


template<class Type>
Foam::List<Type> Foam::surfacePointNumbering::fetchFromOwners
(
    const labelUList& globalIds,
    const UList<Type>& ownedValues
) const
{
    // Ask each other owner for its points; those owned here are here
    List<Type> result(globalIds.size());
    List<DynamicList<label>> asked(Pstream::nProcs());
    List<DynamicList<label>> askedFor(Pstream::nProcs());
    forAll(globalIds, i)
    {
        const label proci = owned_.whichProcID(globalIds[i]);
        const label owned = owned_.toLocal(proci, globalIds[i]);
        if (proci == Pstream::myProcNo())
        {
            result[i] = ownedValues[owned];
        }
        else
        {
            asked[proci].append(owned);
            askedFor[proci].append(i);
        }
    }

    PstreamBuffers questions(Pstream::commsTypes::nonBlocking);
    forAll(asked, proci)
    {
        if (asked[proci].size())
        {
            UOPstream os(proci, questions);
            os << asked[proci];
        }
    }
    labelList recvSizes;
    questions.finishedSends(recvSizes);

    PstreamBuffers answers(Pstream::commsTypes::nonBlocking);
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (!recvSizes[proci])
        {
            continue;
        }
        labelList indices;
        {
            UIPstream is(proci, questions);
            is >> indices;
        }
        List<Type> values(indices.size());
        forAll(indices, i)
        {
            values[i] = ownedValues[indices[i]];
        }
        UOPstream os(proci, answers);
        os << values;
    }
    answers.finishedSends();

    forAll(asked, proci)
    {
        if (asked[proci].empty())
        {
            continue;
        }
        UIPstream is(proci, answers);
        List<Type> values;
        is >> values;
        forAll(values, i)
        {
            result[askedFor[proci][i]] = values[i];
        }
    }
    return result;
}

// ************************************************************************* //
