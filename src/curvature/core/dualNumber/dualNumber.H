/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

Class
    Foam::dualNumber

Description
    A value with its derivatives with respect to N inputs (forward-mode
    automatic differentiation).  The element kernels (one triangle: shape,
    area shares, cotangent weights, angles) are templates on their scalar
    type: with scalar they are the forward computation, with
    dualNumber<9> seeded on the triangle's nine coordinates they give the
    element's exact Jacobian, from which the reverse (sensitivity) sweep
    takes its vector-Jacobian product.  So each formula is written once.

    Only what the kernels use is defined: arithmetic, sqr, sqrt, atan2,
    cos, exp and comparisons (of the values; a branch is the branch the
    value takes, so the derivative is that of the branch taken).

SourceFiles
    dualNumber.H

\*---------------------------------------------------------------------------*/

#ifndef dualNumber_H
#define dualNumber_H

#include "scalar.H"
#include "label.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class dualNumber Declaration
\*---------------------------------------------------------------------------*/

template<int N>
class dualNumber
{
public:

    // Public Data

        //- The value
        scalar v;

        //- Its derivatives with respect to the N inputs
        scalar d[N];


    // Constructors

        //- Zero
        dualNumber()
        :
            v(0)
        {
            for (int i = 0; i < N; ++i) d[i] = 0;
        }

        //- A constant (implicit, so that formulas mix constants in)
        dualNumber(const scalar value)
        :
            v(value)
        {
            for (int i = 0; i < N; ++i) d[i] = 0;
        }

        //- The input number `input` of the N, with this value
        static dualNumber variable(const scalar value, const label input)
        {
            dualNumber x(value);
            x.d[input] = 1;
            return x;
        }

        //- f(x) from f and f' at x.v
        static dualNumber chain
        (
            const dualNumber& x,
            const scalar f,
            const scalar dfdx
        )
        {
            dualNumber y(f);
            for (int i = 0; i < N; ++i) y.d[i] = dfdx*x.d[i];
            return y;
        }


    // Member Operators

        dualNumber& operator+=(const dualNumber& b)
        {
            v += b.v;
            for (int i = 0; i < N; ++i) d[i] += b.d[i];
            return *this;
        }

        dualNumber& operator-=(const dualNumber& b)
        {
            v -= b.v;
            for (int i = 0; i < N; ++i) d[i] -= b.d[i];
            return *this;
        }

        dualNumber& operator*=(const dualNumber& b)
        {
            for (int i = 0; i < N; ++i) d[i] = d[i]*b.v + v*b.d[i];
            v *= b.v;
            return *this;
        }

        dualNumber& operator/=(const dualNumber& b)
        {
            const scalar inv = 1/b.v;
            const scalar quotient = v*inv;
            for (int i = 0; i < N; ++i) d[i] = (d[i] - quotient*b.d[i])*inv;
            v = quotient;
            return *this;
        }
};


// * * * * * * * * * * * * * * * Global Operators  * * * * * * * * * * * * * //

template<int N>
inline dualNumber<N> operator-(const dualNumber<N>& a)
{
    return dualNumber<N>::chain(a, -a.v, -1);
}

template<int N>
inline dualNumber<N> operator+(dualNumber<N> a, const dualNumber<N>& b)
{
    return a += b;
}

template<int N>
inline dualNumber<N> operator-(dualNumber<N> a, const dualNumber<N>& b)
{
    return a -= b;
}

template<int N>
inline dualNumber<N> operator*(dualNumber<N> a, const dualNumber<N>& b)
{
    return a *= b;
}

template<int N>
inline dualNumber<N> operator/(dualNumber<N> a, const dualNumber<N>& b)
{
    return a /= b;
}

// Mixed with constants: no derivative work for the constant
template<int N>
inline dualNumber<N> operator+(dualNumber<N> a, const scalar b)
{
    a.v += b;
    return a;
}

template<int N>
inline dualNumber<N> operator+(const scalar a, dualNumber<N> b)
{
    b.v += a;
    return b;
}

template<int N>
inline dualNumber<N> operator-(dualNumber<N> a, const scalar b)
{
    a.v -= b;
    return a;
}

template<int N>
inline dualNumber<N> operator-(const scalar a, const dualNumber<N>& b)
{
    return dualNumber<N>::chain(b, a - b.v, -1);
}

template<int N>
inline dualNumber<N> operator*(const dualNumber<N>& a, const scalar b)
{
    return dualNumber<N>::chain(a, a.v*b, b);
}

template<int N>
inline dualNumber<N> operator*(const scalar a, const dualNumber<N>& b)
{
    return dualNumber<N>::chain(b, a*b.v, a);
}

template<int N>
inline dualNumber<N> operator/(const dualNumber<N>& a, const scalar b)
{
    return dualNumber<N>::chain(a, a.v/b, 1/b);
}

template<int N>
inline dualNumber<N> operator/(const scalar a, const dualNumber<N>& b)
{
    return dualNumber<N>::chain(b, a/b.v, -a/(b.v*b.v));
}


// Comparisons of the values
#define dualNumberComparison(op)                                              \
                                                                              \
template<int N>                                                               \
inline bool operator op(const dualNumber<N>& a, const dualNumber<N>& b)       \
{                                                                             \
    return a.v op b.v;                                                        \
}                                                                             \
                                                                              \
template<int N>                                                               \
inline bool operator op(const dualNumber<N>& a, const scalar b)               \
{                                                                             \
    return a.v op b;                                                          \
}                                                                             \
                                                                              \
template<int N>                                                               \
inline bool operator op(const scalar a, const dualNumber<N>& b)               \
{                                                                             \
    return a op b.v;                                                          \
}

dualNumberComparison(<)
dualNumberComparison(>)
dualNumberComparison(<=)
dualNumberComparison(>=)

#undef dualNumberComparison


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

template<int N>
inline dualNumber<N> sqr(const dualNumber<N>& a)
{
    return dualNumber<N>::chain(a, a.v*a.v, 2*a.v);
}

template<int N>
inline dualNumber<N> sqrt(const dualNumber<N>& a)
{
    const scalar root = std::sqrt(a.v);
    return dualNumber<N>::chain(a, root, 0.5/root);
}

template<int N>
inline dualNumber<N> cos(const dualNumber<N>& a)
{
    return dualNumber<N>::chain(a, std::cos(a.v), -std::sin(a.v));
}

template<int N>
inline dualNumber<N> exp(const dualNumber<N>& a)
{
    const scalar e = std::exp(a.v);
    return dualNumber<N>::chain(a, e, e);
}

template<int N>
inline dualNumber<N> atan2(const dualNumber<N>& y, const dualNumber<N>& x)
{
    // d atan2(y, x) = (x dy - y dx)/(x^2 + y^2)
    const scalar r2 = x.v*x.v + y.v*y.v;
    dualNumber<N> result(std::atan2(y.v, x.v));
    for (int i = 0; i < N; ++i)
    {
        result.d[i] = (x.v*y.d[i] - y.v*x.d[i])/r2;
    }
    return result;
}

//- The value of a scalar or of a dualNumber
inline scalar valueOf(const scalar a) { return a; }

template<int N>
inline scalar valueOf(const dualNumber<N>& a) { return a.v; }


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
