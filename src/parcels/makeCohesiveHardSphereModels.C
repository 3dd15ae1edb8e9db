/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    Registers the family's submodels with the colliding kinematic cloud of
    icoUncoupledKinematicParcelFoam and DPMFoam (basicKinematicCollidingCloud),
    one line a model, as OpenFOAM's makeParcelCollisionModels.H does:
    - collisionModel cohesiveHardSphere;
    - patchInteractionModel cohesiveHardSphere (the tracking's wall hits
      handed to the collision model);
    - pairModel hertzDMT, for pairCollision (the soft-sphere peer);
    - injectionModel randomNonOverlappingInjection;
    - the cloud function object contactCounter.
    Another cloud type needs one more line a model here, never a change to
    a model.

\*---------------------------------------------------------------------------*/

#include "basicKinematicCollidingCloud.H"

#include "CohesiveHardSphere.H"
#include "CohesiveHardSphereWallInteraction.H"
#include "PairHertzDMT.H"
#include "RandomNonOverlappingInjection.H"
#include "ContactCounter.H"
#include "AgglomerateSizes.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makeCollisionModelType(CohesiveHardSphere, basicKinematicCollidingCloud);

makePatchInteractionModelType
(
    CohesiveHardSphereWallInteraction,
    basicKinematicCollidingCloud
);

makePairModelType(PairHertzDMT, basicKinematicCollidingCloud);

makeInjectionModelType
(
    RandomNonOverlappingInjection,
    basicKinematicCollidingCloud
);

makeCloudFunctionObjectType(ContactCounter, basicKinematicCollidingCloud);

makeCloudFunctionObjectType(AgglomerateSizes, basicKinematicCollidingCloud);

// ************************************************************************* //
