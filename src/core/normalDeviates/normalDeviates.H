/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::normalDeviates

Description
    Standard normal deviates that follow from a seed and their index alone,
    so that a run draws the same ones in serial, decomposed (where the
    master draws them in the serial event order) and after a restart that
    continues the count.

Usage
    \verbatim
    normalDeviates deviates(seed, count);   // count: uniform ones drawn before
    const scalar gamma = roughness*deviates.next();
    const label drawn = deviates.count();   // kept for a restart
    \endverbatim

SourceFiles
    normalDeviates.C

See also
    Foam::cohesiveHardSphereWallLaw

\*---------------------------------------------------------------------------*/

#ifndef normalDeviates_H
#define normalDeviates_H

#include "scalar.H"
#include "label.H"

#include <cstdint>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class normalDeviates Declaration
\*---------------------------------------------------------------------------*/

class normalDeviates
{
    // Private data

        std::uint64_t seed_;

        //- Uniform deviates drawn so far
        label count_;


public:

    // Constructors

        //- Construct from a seed, count uniform deviates drawn
        explicit normalDeviates(const label seed, const label count = 0)
        :
            seed_(std::uint64_t(seed)),
            count_(count)
        {}


    // Member Functions

        //- The next uniform deviate, in (0, 1)
        scalar uniform();

        //- The next standard normal deviate
        scalar next();

        //- Uniform deviates drawn so far
        label count() const
        {
            return count_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
