/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "PairHertzDMT.H"
#include "coeffReaders.H"
#include "cohesionModel.H"
#include "hertzDMT.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

template<class CloudType>
const Foam::scalar Foam::PairHertzDMT<CloudType>::hertzDurationCoeff =
    2.8682656991953315;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::PairHertzDMT<CloudType>::collisionDiameter
(
    const typename CloudType::parcelType& p
) const
{
    if (useEquivalentSize_)
    {
        return p.d()*cbrt(volumeFactor_*p.nParticle());
    }
    return p.d();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::PairHertzDMT<CloudType>::PairHertzDMT
(
    const dictionary& dict,
    CloudType& cloud
)
:
    PairModel<CloudType>(dict, cloud, typeName),
    e_(0),
    mu_(0),
    A_(0),
    Dc_(0),
    collisionResolutionSteps_(0),
    useEquivalentSize_(false),
    volumeFactor_(1),
    EEff_(0),
    GEff_(0),
    alpha_(0),
    taborReported_(false)
{
    using namespace coeffReaders;
    const dictionary& coeffs = this->coeffDict();

    // No finite damping gives e = 0
    e_ = getScalar(coeffs, "e", range{0, false, 1, true, false});
    mu_ = getScalar(coeffs, "mu", atLeast(0));
    A_ = getScalar(coeffs, "A", cohesionModel::hamakerRange());
    Dc_ = getScalarOrDefault
    (
        coeffs, "Dc", 2e-10, cohesionModel::contactSeparationRange()
    );
    collisionResolutionSteps_ =
        getScalar(coeffs, "collisionResolutionSteps", atLeast(1));
    useEquivalentSize_ = getSwitch(coeffs, "useEquivalentSize");
    if (useEquivalentSize_)
    {
        volumeFactor_ = getScalar(coeffs, "volumeFactor", above(0));
    }

    // PairModel reads it, negative (absent) for no ramp: checked here
    if (coeffs.found("forceRampTime", keyType::LITERAL))
    {
        getScalar(coeffs, "forceRampTime", above(0));
    }

    // The cloud's material, checked where it is given
    const dictionary& material = this->owner().constProps().dict();
    const scalar E = getScalar
    (
        material, "youngsModulus", cohesionModel::youngsModulusRange()
    );
    const scalar nu = getScalar(material, "poissonsRatio", open(-1, 0.5));

    EEff_ = cohesionModel::effectiveModulus(E, nu);
    GEff_ = E/(2*(1 + nu))/(2*(2 - nu));

    alpha_ = e_ < 1 ? cohesionModels::hertzDMT::tsujiAlpha(e_) : 0;

    Info<< "pairModel hertzDMT: E* = " << EEff_ << " Pa, G* = " << GEff_
        << " Pa; alpha = " << alpha_
        << " (eta = alpha sqrt(m* k_n), k_n = 2 E* sqrt(r* delta)) for the"
        << " dry restitution e = " << e_ << "; adhesion A r*/(6 Dc^2) = "
        << adhesionForce(1) << " r* N/m while in contact; friction mu = "
        << mu_ << " on |F_rep| + F_adh; " << collisionResolutionSteps_
        << " steps per contact time" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::PairHertzDMT<CloudType>::adhesionForce
(
    const scalar rEff
) const
{
    return A_*rEff/(6*sqr(Dc_));
}


template<class CloudType>
Foam::scalar Foam::PairHertzDMT<CloudType>::hertzDuration
(
    const scalar m2OverR,
    const scalar v
) const
{
    if (v <= 0)
    {
        return VGREAT;
    }
    return hertzDurationCoeff*pow(m2OverR/(sqr(EEff_)*v), 0.2);
}


template<class CloudType>
Foam::scalar Foam::PairHertzDMT<CloudType>::bondedHalfPeriod
(
    const scalar m3OverR2
) const
{
    if (A_ <= 0)
    {
        return VGREAT;
    }

    // delta0 = (F_adh/K)^(2/3) = c^2 r*^(1/3), c = (A/(8 Dc^2 E*))^(1/3),
    // so k_n(delta0) = 2 E* sqrt(r* delta0) = 2 E* c r*^(2/3)
    const scalar c = cbrt(A_/(8*sqr(Dc_)*EEff_));
    return constant::mathematical::pi*sqrt(cbrt(m3OverR2)/(2*EEff_*c));
}


template<class CloudType>
void Foam::PairHertzDMT<CloudType>::reportTabor() const
{
    if (A_ <= 0)
    {
        taborReported_ = true;
        return;
    }

    // mu grows as r*^(1/3): the largest parcel with itself; every
    // processor takes part
    scalar dMax = 0;
    for (const typename CloudType::parcelType& p : this->owner())
    {
        dMax = max(dMax, collisionDiameter(p));
    }
    reduce(dMax, maxOp<scalar>());

    if (dMax <= 0)
    {
        // No parcels yet
        return;
    }
    taborReported_ = true;

    const scalar rEff = 0.25*dMax;
    const scalar mu = cohesionModel::hamakerTabor(A_, Dc_, EEff_, rEff);

    if (mu > cohesionModel::maxDMTTabor)
    {
        WarningInFunction
            << "pairModel hertzDMT: Tabor parameter mu = " << mu
            << " at r* = " << rEff << " m (the largest parcels); mu > "
            << cohesionModel::maxDMTTabor << ": outside DMT's range"
            << " (Johnson & Greenwood 1997: DMT below 0.1, JKR above 5),"
            << " where the pull-off force is between DMT's 2 pi w r* and"
            << " JKR's 1.5 pi w r*" << endl;
    }
    else
    {
        Info<< "pairModel hertzDMT: Tabor parameter mu = " << mu
            << " at r* = " << rEff << " m (the largest parcels)" << endl;
    }
}


template<class CloudType>
Foam::label Foam::PairHertzDMT<CloudType>::nSubCycles() const
{
    // Each processor's parcels; the speed is the whole cloud's, so that a
    // pair across processors is bounded too. No early return: every
    // processor reduces.
    scalar UMax = 0;
    scalar m2OverR = VGREAT;
    scalar m3OverR2 = VGREAT;

    for (const typename CloudType::parcelType& p : this->owner())
    {
        // The parcel with itself: m* = m/2, r* = d/4. Over all pairs of
        // parcels both time scales are at least their smallest value for a
        // parcel with itself (they grow with m*^2/r* and m*^3/r*^2, which
        // are quasi-concave in (1/r*, 1/m*)), exactly that for a
        // monodisperse cloud, so that is all it looks at
        const scalar mEff = 0.5*p.mass();
        const scalar rEff = 0.25*collisionDiameter(p);

        UMax = max(UMax, mag(p.U()));
        m2OverR = min(m2OverR, sqr(mEff)/rEff);
        m3OverR2 = min(m3OverR2, pow3(mEff)/sqr(rEff));
    }
    reduce(UMax, maxOp<scalar>());

    if (!taborReported_)
    {
        reportTabor();
    }

    if (m2OverR >= VGREAT)
    {
        return 1;
    }

    const scalar tc = min
    (
        hertzDuration(m2OverR, 2*UMax),
        bondedHalfPeriod(m3OverR2)
    );

    if (tc >= VGREAT)
    {
        return 1;
    }

    const scalar deltaT = this->owner().time().deltaTValue();
    return max(1, label(ceil(deltaT*collisionResolutionSteps_/tc)));
}


template<class CloudType>
void Foam::PairHertzDMT<CloudType>::evaluatePair
(
    typename CloudType::parcelType& pA,
    typename CloudType::parcelType& pB
) const
{
    const scalar dA = collisionDiameter(pA);
    const scalar dB = collisionDiameter(pB);

    const vector rAB = pA.position() - pB.position();
    const scalar dist = mag(rAB);
    const scalar delta = 0.5*(dA + dB) - dist;

    const vector n = rAB/(dist + VSMALL);
    const vector UAB = pA.U() - pB.U();
    const scalar deltaDotHalf = -(UAB & n);
    const scalar deltaT = this->owner().mesh().time().deltaTValue();

    // Far apart, a step from touching either way
    if (delta <= -mag(UAB)*deltaT)
    {
        return;
    }

    const scalar rA = 0.5*dA;
    const scalar rB = 0.5*dB;
    const scalar rEff = rA*rB/(rA + rB);
    const scalar mEff = pA.mass()*pB.mass()/(pA.mass() + pB.mass());
    const scalar sqrtR = sqrt(rEff);
    const scalar K = (4.0/3.0)*EEff_*sqrtR;
    const scalar FPull = adhesionForce(rEff);

    // eta = alpha sqrt(m* k_n) = etaCoeff delta^(1/4)
    const scalar etaCoeff = alpha_*sqrt(2*mEff*EEff_*sqrtR);

    // The force evaluated now acts on the velocities from half a step
    // before to half a step after (the cloud's leapfrog). While the
    // overlap, continued linearly at the rate deltaDot, stays positive over
    // that interval the force is taken at its middle; over an interval in
    // which the pair touches or separates (the overlap, continued
    // linearly, changes sign in it) the normal force is its mean over the
    // part in contact (exact for the linear overlap), so that neither the
    // onset of the adhesion nor the steep start of the damping (its
    // delta^(1/4), averaged) falls on the step grid, which would cost some
    // 0.5/N in the restitution at N steps a contact. The repulsion and the
    // pull; false when the pair is apart throughout the interval.
    auto normal = [&]
    (
        const scalar deltaDot,
        scalar& FRep,
        scalar& FAdh
    )
    {
        const scalar reach = mag(deltaDot)*deltaT;
        scalar hertzMean, dampingMean, inContact;
        if (delta >= 0.5*reach)
        {
            hertzMean = delta*sqrt(delta);
            dampingMean = sqrt(sqrt(delta));
            inContact = 1;
        }
        else if (delta > -0.5*reach)
        {
            const scalar top = delta + 0.5*reach;
            hertzMean = pow(top, 2.5)/(2.5*reach);
            dampingMean = pow(top, 1.25)/(1.25*reach);
            inContact = top/reach;
        }
        else
        {
            return false;
        }
        FRep = K*hertzMean + etaCoeff*dampingMean*deltaDot;
        FAdh = inContact*FPull;
        return true;
    };

    // The velocities are half a step behind the positions: the overlap
    // rate now, predicted by the pair's own normal force
    scalar FRep = 0, FAdh = 0;
    if (!normal(deltaDotHalf, FRep, FAdh))
    {
        return;
    }
    const scalar deltaDot = deltaDotHalf - 0.5*deltaT*(FRep - FAdh)/mEff;
    if (!normal(deltaDot, FRep, FAdh))
    {
        return;
    }

    const scalar ramp = this->forceCoeff(pA, pB);

    const vector fN = ramp*(FRep - FAdh)*n;
    pA.f() += fN;
    pB.f() -= fN;

    if (delta <= 0)
    {
        // Touches, or has left, within the interval: no contact record,
        // no tangential force
        return;
    }

    const scalar sqrtRDelta = sqrtR*sqrt(delta);
    const scalar eta = etaCoeff*sqrt(sqrt(delta));

    // Tangential: slip of A's contact point over B's, the contact point
    // in the middle of the overlap (lever arms r - delta/2), so that the
    // lever arms add up to the distance of the centres and the pair's
    // angular momentum is kept
    const scalar lA = rA - 0.5*delta;
    const scalar lB = rB - 0.5*delta;
    const vector USlip =
        UAB - (UAB & n)*n - ((lA*pA.omega() + lB*pB.omega()) ^ n);

    vector& xiAB =
        pA.collisionRecords().matchPairRecord
        (
            pB.origProc(),
            pB.origId()
        ).collisionData();

    vector& xiBA =
        pB.collisionRecords().matchPairRecord
        (
            pA.origProc(),
            pA.origId()
        ).collisionData();

    // Keep the stored slip in the tangent plane, at its length, as the
    // pair turns
    vector xi = xiAB;
    const scalar xiMag = mag(xi);
    xi -= (xi & n)*n;
    const scalar xiInPlane = mag(xi);
    if (xiInPlane > VSMALL)
    {
        xi *= xiMag/xiInPlane;
    }

    xi += USlip*deltaT;

    const scalar kT = 8*GEff_*sqrtRDelta;
    vector fT = -kT*xi - eta*USlip;

    // The slider's load: the repulsion's magnitude plus the adhesion (in
    // DMT the Hertz force carries both the load and the pull)
    const scalar fTMax = mu_*(mag(FRep) + FAdh);
    const scalar fTMag = mag(fT);
    if (fTMag > fTMax)
    {
        // Slides: the trial force scaled to the slider's limit, carried by
        // the spring alone (xi = -F_t/k_t), so that a reversal starts from
        // the limit
        fT *= fTMax/fTMag;
        xi = -fT/kT;
    }

    xiAB = xi;
    xiBA = -xi;

    fT *= ramp;
    pA.f() += fT;
    pB.f() -= fT;

    pA.torque() += (-lA*n) ^ fT;
    pB.torque() += (lB*n) ^ (-fT);
}


// ************************************************************************* //
