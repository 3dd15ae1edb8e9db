/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::DecomposedExchange

Description
    The spheres of a decomposed run between the processors and the master,
    which runs the step's events as a serial run would:
    - referParticles(): the particles InteractionLists refers to this
      processor (across processor patches, and periodic images), by key
      and position;
    - gatherSpheres(): every processor's spheres, the tracking's wall hits
      and what each processor was referred, on the master, where the
      referred particles become periodic images of the gathered spheres;
    - scatterOutcomes(): each processor's stepOutcome from the master.

    Chains of events across processors, walls beside processor patches and
    corners of periodic boxes are then the serial ones on every
    decomposition.

SourceFiles
    DecomposedExchange.C

See also
    Foam::SphereGather
    Foam::stepOutcome

\*---------------------------------------------------------------------------*/

#ifndef DecomposedExchange_H
#define DecomposedExchange_H

#include "stepSpheres.H"
#include "stepOutcome.H"
#include "periodicTranslations.H"
#include "InteractionLists.H"
#include "CohesiveHardSphereWallInteraction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class DecomposedExchange Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class DecomposedExchange
{
    typedef typename CloudType::parcelType parcelType;

    typedef CohesiveHardSphereWallInteraction
    <
        typename CloudType::kinematicCloudType
    > wallInteraction;


    // Private data

        //- The cloud
        CloudType& cloud_;

        //- Translations onto the periodic images
        const periodicTranslations& periods_;

        //- Particles referred to this processor: keys and positions
        DynamicList<labelPair> seenKeys_;
        DynamicList<point> seenAt_;

        //- This processor's particles in the cells it refers to others
        DynamicList<label> exported_;


public:

    // Constructors

        //- Construct for the cloud and its periods
        DecomposedExchange
        (
            CloudType& cloud,
            const periodicTranslations& periods
        );

        //- No copy construct
        DecomposedExchange(const DecomposedExchange&) = delete;


    // Member Functions

        //- The particles the lists refer to this processor, and this
        //  processor's spheres that they refer to others
        void referParticles
        (
            InteractionLists<parcelType>& il,
            const stepSpheres& spheres
        );

        //- Every processor's spheres (nSpheres in all) on the master, with
        //  the tracking's wall hits (handOff, may be null) undone and the
        //  images from what each processor was referred
        void gatherSpheres
        (
            const label nSpheres,
            stepSpheres& spheres,
            wallInteraction* handOff
        );

        //- Each processor's outcome (master: all of them) into its own
        //  entry of outcomes
        void scatterOutcomes(List<stepOutcome>& outcomes);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "DecomposedExchange.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
