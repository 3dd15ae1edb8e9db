/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "normalDeviates.H"
#include "mathematicalConstants.H"

#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- splitmix64's finaliser of h advanced by v: a 64-bit hash of the pair
std::uint64_t mix(const std::uint64_t h, const std::int64_t v)
{
    std::uint64_t z = h + (std::uint64_t(v) + 1)*0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30))*0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27))*0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::normalDeviates::normalDeviates
(
    const label seed,
    const labelPair& key,
    const label step,
    const label collision
)
:
    seed_
    (
        mix(mix(mix(mix(std::uint64_t(seed), key.first()), key.second()), step),
            collision)
    ),
    count_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::normalDeviates::uniform()
{
    // Counter-based: splitmix64 (Steele, Lea & Flood 2014) of the seed's
    // stream at count_, so that a deviate follows from the seed and its
    // index alone
    std::uint64_t z =
        seed_*0x9E3779B97F4A7C15ull + std::uint64_t(count_ + 1)*0xBF58476D1CE4E5B9ull;
    ++count_;
    z = (z ^ (z >> 30))*0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27))*0x94D049BB133111EBull;
    z ^= z >> 31;

    // 53 bits, shifted off zero
    return (scalar(z >> 11) + 0.5)/9007199254740992.0;
}


Foam::scalar Foam::normalDeviates::next()
{
    // Box-Muller, of two uniform deviates
    const scalar u1 = uniform();
    const scalar u2 = uniform();
    return
        std::sqrt(-2*std::log(u1))
       *std::cos(constant::mathematical::twoPi*u2);
}


// ************************************************************************* //
