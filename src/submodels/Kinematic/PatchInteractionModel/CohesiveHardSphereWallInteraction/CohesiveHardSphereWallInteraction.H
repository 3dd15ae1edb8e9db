/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::CohesiveHardSphereWallInteraction

Group
    grpLagrangianIntermediatePatchInteractionSubModels

Description
    Patch interaction model that hands the wall hits of the cloud's own
    tracking to collisionModel cohesiveHardSphere, so that one wall law
    acts however far a particle moves in a step.

    A particle whose centre reaches a wall face while the cloud tracks it
    has moved more than its radius towards the wall in the step. Here it is
    reflected (its velocity mirrored in the face's plane, so that it stays
    in the domain) and the hit recorded: the key of the particle, the step
    fraction and the face's plane. The collision model then undoes the
    reflections, so that its straight path is the one the particle had,
    finds where its surface met the wall and lets the wall law decide the
    outcome, as for a particle that touched the wall with its surface only.

    A particle that reaches a patch that is not a wall escapes, and its key
    is kept for the tracking's books (TrackingBooks); cyclic, empty,
    symmetry and wedge patches are the tracking's own.

Usage
    In constant/kinematicCloudProperties, subModels (no coefficients of its
    own; it needs collisionModel cohesiveHardSphere, whose
    cohesiveHardSphereCoeffs stand for them, and is required there with a
    walls dictionary):
    \verbatim
    patchInteractionModel cohesiveHardSphere;
    \endverbatim

SourceFiles
    CohesiveHardSphereWallInteraction.C

See also
    Foam::CohesiveHardSphere
    Foam::cohesiveHardSphereWallLaw
    doc/walls.md

\*---------------------------------------------------------------------------*/

#ifndef CohesiveHardSphereWallInteraction_H
#define CohesiveHardSphereWallInteraction_H

#include "PatchInteractionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
               Class CohesiveHardSphereWallInteraction Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class CohesiveHardSphereWallInteraction
:
    public PatchInteractionModel<CloudType>
{
    // Private data

        //- The hits since the last clearHits, in the order they happened
        //  on this processor: particle key, step fraction, a point of the
        //  face's plane and its outward unit normal
        DynamicList<labelPair> keys_;
        DynamicList<scalar> fractions_;
        DynamicList<point> points_;
        DynamicList<vector> normals_;

        //- The keys of the particles that escaped through a patch since
        //  the last clearEscaped, on this processor
        DynamicList<labelPair> escaped_;


public:

    //- Runtime type information
    TypeName("cohesiveHardSphere");


    // Constructors

        //- Construct from dictionary
        CohesiveHardSphereWallInteraction
        (
            const dictionary& dict,
            CloudType& owner
        );

        //- Construct copy
        CohesiveHardSphereWallInteraction
        (
            const CohesiveHardSphereWallInteraction<CloudType>& pim
        );

        //- Construct and return a clone
        virtual autoPtr<PatchInteractionModel<CloudType>> clone() const
        {
            return autoPtr<PatchInteractionModel<CloudType>>
            (
                new CohesiveHardSphereWallInteraction<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~CohesiveHardSphereWallInteraction() = default;


    // Member Functions

        //- Reflect a particle at a wall and record the hit; let it escape
        //  through any other patch
        virtual bool correct
        (
            typename CloudType::parcelType& p,
            const polyPatch& pp,
            bool& keepParticle
        );

        const DynamicList<labelPair>& keys() const
        {
            return keys_;
        }

        const DynamicList<scalar>& fractions() const
        {
            return fractions_;
        }

        const DynamicList<point>& points() const
        {
            return points_;
        }

        const DynamicList<vector>& normals() const
        {
            return normals_;
        }

        //- Forget the hits (once the collision model has taken them)
        void clearHits();

        const DynamicList<labelPair>& escaped() const
        {
            return escaped_;
        }

        //- Forget the escapes (once the tracking's books have them)
        void clearEscaped()
        {
            escaped_.clear();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "CohesiveHardSphereWallInteraction.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
