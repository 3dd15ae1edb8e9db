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
    const periodicLocator& locator
)
:
    cloud_(cloud),
    locator_(locator)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
typename Foam::AgglomerateInjector<CloudType>::parcelType&
Foam::AgglomerateInjector<CloudType>::inject
(
    const cohesiveHardSphereLaw::sphere& agglomerate,
    const parcelType& parent
)
{
    point x(agglomerate.x);
    label celli = locator_.locate(x);

    if (celli < 0)
    {
        WarningInFunction
            << "Agglomerate centre " << agglomerate.x << " is outside the mesh:"
            << " placed at its parent's position " << parent.position() << endl;
        x = parent.position();
        celli = parent.cell();
    }

    parcelType* pPtr = new parcelType(cloud_.pMesh(), x, celli);
    parcelType& p = *pPtr;

    const scalar d = 2*agglomerate.r;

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

    return p;
}


template<class CloudType>
void Foam::AgglomerateInjector<CloudType>::remove(parcelType& parent)
{
    cloud_.deleteParticle(parent);
}


// ************************************************************************* //
