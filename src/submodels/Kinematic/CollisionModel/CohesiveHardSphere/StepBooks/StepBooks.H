/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::StepBooks

Description
    The parcel and mass books of one step of collisionModel
    cohesiveHardSphere, over all processors: parcels after = parcels before
    - agglomerations - depositions, and the mass in flight after plus the
    mass deposited = the mass before, to 1e-12 (compensated sums). When
    they do not hold, the run stops, naming the step, the parcels per
    processor and the particles (origProc, origId) missing or duplicated,
    with the processors that held them.

SourceFiles
    StepBooks.C

See also
    Foam::compensatedSum

\*---------------------------------------------------------------------------*/

#ifndef StepBooks_H
#define StepBooks_H

#include "DynamicList.H"
#include "labelPair.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class StepBooks Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class StepBooks
{
    // Private data

        //- The cloud
        const CloudType& cloud_;

        //- Parcels and mass of the step's start, over all processors
        label parcels_;
        scalar mass_;

        //- Keys of the given spheres the step merged (where the events
        //  ran), and of the parcels this processor injected
        DynamicList<labelPair> merged_;
        DynamicList<labelPair> injected_;

        //- Masses of the parcels this processor removed and injected, as
        //  the parcels give them
        DynamicList<scalar> removedMass_;
        DynamicList<scalar> injectedMass_;


public:

    // Constructors

        //- Construct for the cloud
        explicit StepBooks(const CloudType& cloud);

        //- No copy construct
        StepBooks(const StepBooks&) = delete;


    // Member Functions

        //- Open the step's books: parcels and mass over all processors
        void begin(const label parcels, const scalar mass);

        //- Parcels of the step's start, over all processors
        label parcels() const
        {
            return parcels_;
        }

        //- A given sphere the step merged into an agglomerate
        void merged(const labelPair& key)
        {
            merged_.append(key);
        }

        //- A parcel this processor injected
        void injected(const labelPair& key, const scalar mass)
        {
            injected_.append(key);
            injectedMass_.append(mass);
        }

        //- A parcel this processor removed
        void removed(const scalar mass)
        {
            removedMass_.append(mass);
        }

        //- Stop when the books do not hold (collective); keysBefore: this
        //  processor's particles at the step's start
        void check
        (
            const label agglomerations,
            const label depositions,
            const scalar depositedMass,
            const UList<labelPair>& keysBefore
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "StepBooks.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
