/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    Registers pairModel hertzDMT with the pairCollision of the colliding
    kinematic cloud of icoUncoupledKinematicParcelFoam and DPMFoam.

\*---------------------------------------------------------------------------*/

#include "basicKinematicCollidingCloud.H"
#include "PairHertzDMT.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makePairModelType(PairHertzDMT, basicKinematicCollidingCloud);

// ************************************************************************* //
