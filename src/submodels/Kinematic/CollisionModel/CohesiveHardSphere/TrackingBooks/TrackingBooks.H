/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::TrackingBooks

Description
    The parcel books of the cloud's own tracking, between two steps of
    collisionModel cohesiveHardSphere, over all processors: the parcels at
    a step's start are those the last step's events left, less those that
    escaped through a patch since (the hand-off, patchInteractionModel
    cohesiveHardSphere, counts them), plus those the injection models added
    since. When they do not hold, the run stops, naming the particles
    (origProc, origId) missing and the processors that held them: a
    particle the tracking lost, or one a cloud function object removed
    (ParticleCollector with removeCollected).

    The books StepBooks keeps are of the events alone; these see the rest
    of the step. They need the hand-off's count of escapes: with another
    patch interaction model they are not kept (the log says so once), nor
    with trackingBooks off.

Usage
    In cohesiveHardSphereCoeffs:
    \verbatim
    trackingBooks   on;     // on (default) | off: a cloud function object
                            // that removes particles
    \endverbatim

SourceFiles
    TrackingBooks.C

See also
    Foam::StepBooks
    Foam::CohesiveHardSphereWallInteraction

\*---------------------------------------------------------------------------*/

#ifndef TrackingBooks_H
#define TrackingBooks_H

#include "CohesiveHardSphereWallInteraction.H"
#include "DynamicList.H"
#include "labelPair.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class TrackingBooks Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class TrackingBooks
{
    // The patch interaction models are the kinematic cloud's
    typedef CohesiveHardSphereWallInteraction
    <
        typename CloudType::kinematicCloudType
    > wallInteraction;


    // Private data

        //- The cloud
        const CloudType& cloud_;

        //- The hand-off that counts the escapes (null: books not kept)
        wallInteraction* handOff_;

        //- Whether the books are kept
        bool active_;

        //- Whether a step's end is recorded (not at a run's first step)
        bool recorded_;

        //- Parcels at the last step's end, over all processors, and the
        //  injection models' parcels added then
        label parcels_;
        label injected_;

        //- This processor's parcels' keys then
        DynamicList<labelPair> keys_;


    // Private Member Functions

        //- The parcels all injection models have added in the run
        label injectedTotal() const;


public:

    // Constructors

        //- Construct for the cloud, its hand-off (or null) and
        //  cohesiveHardSphereCoeffs
        TrackingBooks
        (
            const CloudType& cloud,
            wallInteraction* handOff,
            const dictionary& coeffs
        );

        //- No copy construct
        TrackingBooks(const TrackingBooks&) = delete;


    // Member Functions

        //- At a step's start, every processor: stop unless the parcels
        //  (over all processors; keysNow: this processor's) are the last
        //  step's, less the escapes, plus the injected
        void check(const label parcels, const UList<labelPair>& keysNow);

        //- At a step's end, every processor: the parcels the events left
        void record();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "TrackingBooks.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
