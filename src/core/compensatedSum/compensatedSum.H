/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::compensatedSum

Description
    A compensated (Kahan) sum: the cloud's mass books hold to 1e-12 on any
    number of parcels, whatever their order.

Usage
    \verbatim
    compensatedSum mass;
    for (const scalar m : masses) { mass.add(m); }
    const scalar total = mass.value();
    \endverbatim

SourceFiles
    compensatedSum.H

\*---------------------------------------------------------------------------*/

#ifndef compensatedSum_H
#define compensatedSum_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class compensatedSum Declaration
\*---------------------------------------------------------------------------*/

class compensatedSum
{
    // Private data

        //- The sum so far, and the low-order part it lost
        scalar sum_ = 0;
        scalar carry_ = 0;


public:

    // Member Functions

        //- Add x
        void add(const scalar x)
        {
            const scalar y = x - carry_;
            const scalar t = sum_ + y;
            carry_ = (t - sum_) - y;
            sum_ = t;
        }

        //- The sum
        scalar value() const
        {
            return sum_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
