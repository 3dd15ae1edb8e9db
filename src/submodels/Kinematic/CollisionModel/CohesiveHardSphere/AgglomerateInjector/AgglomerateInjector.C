/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "AgglomerateInjector.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::AgglomerateInjector<CloudType>::AgglomerateInjector
(
    CloudType& cloud,
    ParcelMover<CloudType>& mover
)
:
    cloud_(cloud),
    mover_(mover)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
typename Foam::AgglomerateInjector<CloudType>::parcelType&
Foam::AgglomerateInjector<CloudType>::inject
(
    const cohesiveHardSphereLaw::sphere& agglomerate,
    const parcelType& parent,
    const vector& toCentre
)
{
    parcelType* pPtr =
        new parcelType(cloud_.pMesh(), parent.position(), parent.cell());
    parcelType& p = *pPtr;

    const scalar d = 2*agglomerate.r;

    // The key of the parent it goes in at, the pair's smaller (the parent
    // goes): one whatever processor makes it, as serially
    p.origProc() = parent.origProc();
    p.origId() = parent.origId();
    p.typeId() = parent.typeId();
    p.nParticle() = 1;
    p.d() = d;
    p.dTarget() = d;
    p.rho() = agglomerate.m/(constant::mathematical::pi/6*pow3(d));
    p.U() = agglomerate.U;
    p.age() = parent.age();
    p.f() = Zero;
    p.torque() = Zero;
    p.angularMomentum() = p.momentOfInertia()*agglomerate.omega;

    cloud_.addParticle(pPtr);
    mover_.add(p, toCentre);

    return p;
}


template<class CloudType>
void Foam::AgglomerateInjector<CloudType>::remove(parcelType& parent)
{
    cloud_.deleteParticle(parent);
}


// ************************************************************************* //
