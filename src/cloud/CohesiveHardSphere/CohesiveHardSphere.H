/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::CohesiveHardSphere

Group
    grpLagrangianIntermediateCollisionSubModels

Description
    Cohesive hard-sphere collision model with agglomeration (Kosinski &
    Hoffmann, Chem. Eng. Sci. 65 (2010) 3231-3239) for colliding kinematic
    clouds (icoUncoupledKinematicParcelFoam, DPMFoam).

    After each step's linear track, every contact of the step is found and
    collided in time order (stepCollisions) by the cohesiveHardSphereLaw:
    - each particle is taken to have moved in a straight line at its
      velocity over the step, from x - U dt to x;
    - neighbours are those within reach in the step, found cell by cell
      through OpenFOAM's InteractionLists, which also refer the periodic
      images of particles across cyclic patches; its range (twice the
      largest radius plus four times the largest displacement per step,
      with 50% headroom) grows by itself when needed. Each step a pair of
      cells is searched only if their gap is within reach of the relative
      motion of their particles (twice the largest radius plus twice the
      largest relative displacement in the step), so particles that move
      together in a fast flow search no further than slow ones;
    - particles that collided are moved to where their new paths end;
      agglomerates replace their parents as new parcels
      (AgglomerateInjector);
    - walls: a particle's surface, not its centre, touches a wall face
      (smooth, restitution 1, no adhesion, as in the paper). A particle that
      moves more than its radius towards a wall in one step reaches it with
      its centre in the cloud's own tracking first, where the cloud's
      patchInteractionModel acts (rebound with e = 1 matches).

    Every parcel must be one particle (parcelBasisType fixed, nParticle 1).
    Serial runs only, for now: a decomposed run stops.

    Cumulative counts of collisions, bounces, agglomerations, repeats (the
    paper reading of Eq. 21) and wall collisions are written every step to
    postProcessing/<cloud>/cohesiveHardSphere/<startTime>/collisions.dat,
    summarised in the log and kept in the cloud's output properties, so a
    restarted run continues them.

Usage
    In constant/kinematicCloudProperties, with libs ("libcohesiveHardSphere.so")
    in system/controlDict:
    \verbatim
    subModels
    {
        collisionModel  cohesiveHardSphere;

        cohesiveHardSphereCoeffs
        {
            e                    0.9;
            f                    0.15;
            tangentialCriterion  paper;
            agglomerateInertia   paper;
            agglomeration        on;
            cohesion             hamakerContact;
            hamakerContactCoeffs { A 1e-19; E 7e10; nu 0.16; }
        }
    }
    \endverbatim

SourceFiles
    CohesiveHardSphere.C

\*---------------------------------------------------------------------------*/

#ifndef CohesiveHardSphere_H
#define CohesiveHardSphere_H

#include "CollisionModel.H"
#include "InteractionLists.H"
#include "writeFile.H"
#include "cohesiveHardSphereLaw.H"
#include "stepCollisions.H"
#include "periodicTranslations.H"
#include "AgglomerateInjector.H"
#include "ParcelMover.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class CohesiveHardSphere Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class CohesiveHardSphere
:
    public CollisionModel<CloudType>
{
public:

    typedef typename CloudType::parcelType parcelType;


private:

    // Private data types

        //- Wall faces near the step's particles, from the cell structure
        class cellWallFaces;


    // Private data

        //- The collision law
        const cohesiveHardSphereLaw law_;

        //- Moves collided parcels and new agglomerates
        ParcelMover<CloudType> mover_;

        //- Puts agglomerates into the cloud
        AgglomerateInjector<CloudType> injector_;

        //- Direct and referred neighbour cells, built on first need
        autoPtr<InteractionLists<parcelType>> il_;

        //- The range il_ was built for [m]
        scalar range_;

        //- Wall faces of the mesh
        List<stepCollisions::wallFace> walls_;

        //- Index in walls_ of a wall face of the mesh
        Map<label> wallOfFace_;

        //- Wall faces in range of each cell: indices into walls_
        labelListList cellWalls_;

        //- The step's particles, their cells, their spheres at the start of
        //  their straight paths, where the tracking left them, their keys,
        //  and the periodic images; kept between steps for their storage
        DynamicList<parcelType*> parcels_;
        DynamicList<label> cellOf_;
        DynamicList<stepCollisions::sphere> spheres_;
        DynamicList<point> xEnd_;
        DynamicList<labelPair> keys_;
        DynamicList<stepCollisions::image> images_;

        //- The particles cell by cell, for the referred cells
        labelList cellStart_;
        labelList cellOrder_;
        //- The walls near each particle, and the step's events
        autoPtr<cellWallFaces> wallSource_;
        autoPtr<stepCollisions> step_;

        //- Cumulative counts
        label collisions_;
        label bounces_;
        label agglomerations_;
        label repeats_;
        label wallCollisions_;

        //- postProcessing/<cloud>/cohesiveHardSphere/<startTime>/collisions.dat
        functionObjects::writeFile file_;


    // Private Member Functions

        //- Stop where the model cannot serve
        void checkCase() const;

        //- Build il_ and the lists from it for at least this range
        void buildInteractionLists(const scalar range);

        //- Refer the particles near cyclic and processor patches: periodic
        //  images of this processor's and halo spheres of the neighbours'
        //  (appended to keys_, spheres_, images_)
        void referParticles();

        //- Stop on parcels of more than one particle
        void checkParcel(const parcelType& p) const;

        //- Write the counters: file, log, output properties
        void writeCounts(const stepCollisions::counts& step);


public:

    //- Runtime type information
    TypeName("cohesiveHardSphere");


    // Constructors

        //- Construct from dictionary
        CohesiveHardSphere(const dictionary& dict, CloudType& owner);

        //- Construct copy: not implemented (the cloud never copies it)
        CohesiveHardSphere(const CohesiveHardSphere<CloudType>& cm);

        //- Construct and return a clone
        virtual autoPtr<CollisionModel<CloudType>> clone() const
        {
            return autoPtr<CollisionModel<CloudType>>
            (
                new CohesiveHardSphere<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~CohesiveHardSphere() = default;


    // Member Functions

        //- Hard spheres need no sub-cycles
        virtual label nSubCycles() const
        {
            return 1;
        }

        //- Collide every contact of the step, in time order
        virtual void collide();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "CohesiveHardSphere.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
