/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::normalDeviates

Description
    Standard normal deviates that follow from a seed and their index alone.
    A collision's stream follows from the seed, the key of its sphere, the
    step and the sphere's collisions before it in the step: a run draws the
    same ones in serial, decomposed and after a restart (the step index
    continues), whatever the order in which the step's collisions are
    decided and whatever other spheres do.

Usage
    \verbatim
    normalDeviates deviates(seed);                   // one stream of a seed
    normalDeviates mine(seed, key, step, collision); // one collision's
    const scalar gamma = roughness*mine.next();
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
#include "labelPair.H"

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

        //- Construct the stream of one collision: of the seed, the key of
        //  the sphere, the step's index and the sphere's collisions before
        //  this one in the step
        normalDeviates
        (
            const label seed,
            const labelPair& key,
            const label step,
            const label collision
        );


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
