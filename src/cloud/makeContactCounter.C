/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    Registers the cloud function object contactCounter with the colliding
    kinematic cloud of icoUncoupledKinematicParcelFoam and DPMFoam.

\*---------------------------------------------------------------------------*/

#include "basicKinematicCollidingCloud.H"
#include "ContactCounter.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makeCloudFunctionObjectType(ContactCounter, basicKinematicCollidingCloud);

// ************************************************************************* //
