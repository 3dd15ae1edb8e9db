/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    Registers patchInteractionModel cohesiveHardSphere (the wall hits of the
    cloud's tracking handed to collisionModel cohesiveHardSphere) with the
    colliding kinematic cloud of icoUncoupledKinematicParcelFoam and
    DPMFoam.

\*---------------------------------------------------------------------------*/

#include "basicKinematicCollidingCloud.H"
#include "CohesiveHardSphereWallInteraction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makePatchInteractionModelType
(
    CohesiveHardSphereWallInteraction,
    basicKinematicCollidingCloud
);

// ************************************************************************* //
