/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::ReferralRange

Description
    OpenFOAM's InteractionLists for collisionModel cohesiveHardSphere, and
    the range they are built for: twice the largest radius plus four times
    the largest displacement per step (contact, both paths, doubled for
    paths that collisions change), the same on every processor, with
    headroom; built on first need and again whenever a step's reach
    exceeds the range.

    The lists refer the periodic images of particles across cyclic
    patches, the particles beyond processor patches, and the wall faces
    near each cell (WallFaces takes those at each build). The model uses
    the lists' referral of particles and the wall faces they find, not
    their parcel clones' cell-pair search.

SourceFiles
    ReferralRange.C

See also
    Foam::InteractionLists
    Foam::WallFaces

\*---------------------------------------------------------------------------*/

#ifndef ReferralRange_H
#define ReferralRange_H

#include "InteractionLists.H"
#include "WallFaces.H"
#include "periodicTranslations.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class ReferralRange Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class ReferralRange
{
    typedef typename CloudType::parcelType parcelType;


    // Private data

        //- The cloud
        const CloudType& cloud_;

        //- Translations onto the periodic images
        const periodicTranslations& periods_;

        //- The lists, built on first need
        autoPtr<InteractionLists<parcelType>> il_;

        //- The range il_ was built for [m]
        scalar range_;


    // Private Member Functions

        //- Build the lists for this range, and the walls' faces from them
        void build
        (
            const scalar range,
            WallFaces<CloudType>& walls,
            stepCollisions& step
        );


public:

    // Constructors

        //- Construct for the cloud and its periods; no lists yet
        ReferralRange
        (
            const CloudType& cloud,
            const periodicTranslations& periods
        );

        //- No copy construct
        ReferralRange(const ReferralRange&) = delete;


    // Member Functions

        //- Whether the lists are built (none while no processor has a
        //  particle)
        bool valid() const
        {
            return il_.valid();
        }

        //- The lists
        InteractionLists<parcelType>& lists()
        {
            return *il_;
        }

        //- The range the lists were built for [m]
        scalar range() const
        {
            return range_;
        }

        //- (Re)build the lists if the step's reach exceeds their range,
        //  from the largest radius and speed on this processor; the
        //  scheduler's storage is freed for the build
        void update
        (
            scalar rMax,
            scalar UMax,
            const scalar dt,
            WallFaces<CloudType>& walls,
            stepCollisions& step
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "ReferralRange.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
