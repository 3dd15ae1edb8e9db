/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::ContactCounter

Group
    grpLagrangianIntermediateFunctionObjects

Description
    Counts the particle-particle contacts of a soft-sphere collision model
    (pairCollision), which has no counter of its own, so that its collisions
    and agglomerates can be set beside those of cohesiveHardSphere.

    A contact is a pair record in the parcels' collisionRecords: pairCollision
    makes one for each parcel of a pair when they overlap and drops it at the
    first collision evaluation that finds them apart. After every move of
    every move-collide sub-cycle (postMove) a parcel's records are compared
    with those it had the last time: a new one is a contact onset, a lost one
    a contact end. Each pair is counted once, by the parcel of the lower
    (origProc, origId).

    Onsets are the soft-sphere's collisions; contacts still open at the end
    are bonded pairs, its agglomerations. Cumulative onsets and ends, and the
    contacts open, are written every step to
    postProcessing/<cloud>/contactCounter/<startTime>/contacts.dat (a '#'
    header naming the columns, time first). Counts start from the start of
    the run: the contacts open at a restart count as onsets.

Usage
    In constant/kinematicCloudProperties, with libs ("libcohesiveHardSphere.so")
    in system/controlDict:
    \verbatim
    cloudFunctions
    {
        contacts
        {
            type    contactCounter;
        }
    }
    \endverbatim

SourceFiles
    ContactCounter.C

See also
    Foam::PairCollision
    Foam::PairHertzDMT
    Foam::CohesiveHardSphere
    doc/function-objects.md

\*---------------------------------------------------------------------------*/

#ifndef ContactCounter_H
#define ContactCounter_H

#include "CloudFunctionObject.H"
#include "HashTable.H"
#include "labelPair.H"
#include "writeFile.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class ContactCounter Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class ContactCounter
:
    public CloudFunctionObject<CloudType>
{
    // Private data

        //- The others, by (origProc, origId), each parcel touched when last
        //  seen; parcels without contacts are not kept
        HashTable<List<labelPair>, labelPair, Hash<labelPair>> contacts_;

        //- Cumulative contact onsets and ends
        label onsets_;
        label ends_;

        //- postProcessing/<cloud>/contactCounter/<startTime>/contacts.dat
        functionObjects::writeFile file_;


public:

    //- Runtime type information
    TypeName("contactCounter");


    // Constructors

        //- Construct from dictionary
        ContactCounter
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy
        ContactCounter(const ContactCounter<CloudType>& cc);

        //- Construct and return a clone
        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new ContactCounter<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~ContactCounter() = default;


    // Member Functions

        //- Contacts open now, each pair once
        label open() const;

        //- Compare the parcel's pair records with those it had
        virtual void postMove
        (
            typename CloudType::parcelType& p,
            const scalar dt,
            const point& position0,
            bool& keepParticle
        );

        //- Write the counts of the step
        virtual void postEvolve();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "ContactCounter.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
