/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "PstreamBuffers.H"

// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

template<class Type>
Foam::List<Foam::List<Type>> Foam::decomposedCopies::exchanged
(
    const UList<DynamicList<Type>>& toEach
)
{
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    forAll(toEach, proci)
    {
        UOPstream send(proci, buffers);
        send << List<Type>(toEach[proci]);
    }
    buffers.finishedSends();
    List<List<Type>> received(Pstream::nProcs());
    forAll(received, proci)
    {
        UIPstream receive(proci, buffers);
        receive >> received[proci];
    }
    return received;
}


// ************************************************************************* //
