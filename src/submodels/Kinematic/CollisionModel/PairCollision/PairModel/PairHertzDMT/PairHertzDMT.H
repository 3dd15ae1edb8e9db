/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::PairHertzDMT

Description
    The resolved contact of the cohesion law hertzDMT as a soft-sphere pair
    model of OpenFOAM's pairCollision: Hertz elasticity, Tsuji's viscous
    damping and a DMT adhesion force while the spheres overlap, with a
    Mindlin spring and a Coulomb slider tangentially.

    Normal, overlap delta > 0, unit normal n from B to A, delta' the rate at
    which the overlap grows; the force on A along n:

        F_rep = (4/3) E* sqrt(r*) delta^(3/2) + eta delta',
        eta   = alpha sqrt(m* k_n),  k_n = 2 E* sqrt(r* delta),
        F_n   = F_rep - F_adh,       F_adh = A r* /(6 Dc^2),

    exactly as hertzDMT writes it: E* = E/(2 (1 - nu^2)) from the cloud's
    constantProperties youngsModulus and poissonsRatio (as
    pairSpringSliderDashpot; one material for the whole cloud), k_n the
    Hertz tangent stiffness, alpha the one of hertzDMT (tsujiAlpha) whose
    dry head-on restitution is e at any speed, F_adh the paper's Hamaker
    force at contact (Eq. 30), DMT's pull-off force 2 pi w r* with
    w = A/(12 pi Dc^2). r* = dA dB/(2 (dA + dB)), m* = mA mB/(mA + mB).
    Head-on, it is the contact hertzDMT tabulates: a pair sticks below
    hertzDMT's critical speed and otherwise departs at its e_eff.

    Tangential: the slip xi of the contact points, accumulated in the
    pair's collision records while the spheres overlap (kept in the
    tangent plane at its length), a spring k_t = 8 G* sqrt(r* delta)
    (Mindlin's, with G* = G/(2 (2 - nu)), G = E/(2 (1 + nu)), as
    pairSpringSliderDashpot) and a dashpot of the normal eta (Tsuji et al.
    1992, as pairSpringSliderDashpot):

        F_t = -k_t xi - eta u_slip,   |F_t| <= mu (|F_rep| + F_adh).

    The slider's load is the reading of the paper's Eq. 7 that hertzDMT
    uses (friction on |Jn,a| + Jn,c): the repulsion's magnitude plus the
    adhesion, which is what presses the contact. At the slider's limit the
    spring is reset to carry the sliding force, so that a reversal starts
    from the limit. The contact point is in the middle of the overlap, so
    that the pair's angular momentum is kept exactly.

    Time steps: where a pair touches or separates within the interval over
    which a step's force acts, the normal force is its mean over the part
    in contact, so that the adhesion switches on and off within the step
    rather than on the step grid. A pair that is apart at the step but
    touches within the interval feels that mean, without a collision
    record. The restitution converges at
    first order in the step: at N = 40 steps a contact within about 1e-4
    of the resolved contact from 3 times the critical speed up, within
    2e-3 just above it, where the slow exit against the pull is hardest
    to resolve.

    Sub-cycles: pairCollision moves and collides nSubCycles() times a step,
    each sub-cycle a collisionResolutionSteps'th of the shortest contact
    time scale of the cloud: the smaller of Hertz's duration of a whole
    impact, 2.868 (m*^2/(r* E*^2 v))^(1/5), at the worst relative speed
    v = 2 max|U|, and, with adhesion, half the period of small oscillations
    of a bonded pair about its rest overlap delta0 = (F_adh/K)^(2/3),
    pi sqrt(m* /k_n(delta0)), both taken for each parcel with itself, which
    bounds them over all pairs of parcels. The tangential spring oscillates
    about 1.8 times faster (k_t/k_n = 2 (1 - nu)/(2 - nu) on 2/7 of m*);
    pairSpringSliderDashpot counts its steps on an estimate 0.61 times
    Hertz's duration.

    With useEquivalentSize a parcel collides as a sphere of the diameter
    d cbrt(volumeFactor nParticle) and the mass of one particle, as in
    pairSpringSliderDashpot. forceRampTime, when given, ramps the forces
    in over the parcels' age (PairModel). The Tabor parameter of the
    largest parcels with themselves is logged once, with a warning above
    0.1 (outside DMT's range, as hertzDMT).

Usage
    In constant/kinematicCloudProperties, subModels, with
    libs ("libcohesiveHardSphere.so") in system/controlDict; the particles'
    material is youngsModulus and poissonsRatio of constantProperties:
    \verbatim
    collisionModel  pairCollision;
    pairCollisionCoeffs
    {
        maxInteractionDistance      10e-6;   // the largest diameter [m]
        writeReferredParticleCloud  no;
        pairModel       hertzDMT;
        hertzDMTCoeffs
        {
            e                           0.9;     // dry head-on restitution, (0, 1]
            mu                          0.15;    // Coulomb friction, >= 0
            A                           1e-19;   // Hamaker constant [J], >= 0
            Dc                          2e-10;   // contact separation [m], > 0 (default)
            collisionResolutionSteps    40;      // steps per contact time, >= 1
            useEquivalentSize           no;
            // volumeFactor             1;       // > 0, with useEquivalentSize
            // forceRampTime            1e-6;    // [s], > 0 (default: none)
        }
        wallModel       wallSpringSliderDashpot;    // OpenFOAM's; here one
        wallSpringSliderDashpotCoeffs               // that never sets the
        {                                           // sub-cycles
            useEquivalentSize   no;
            collisionResolutionSteps 1;
            youngsModulus       1e3;
            poissonsRatio       0.16;
            alpha               0;
            b                   1.5;
            mu                  0;
            cohesionEnergyDensity 0;
        }
    }
    \endverbatim

SourceFiles
    PairHertzDMT.C

See also
    Foam::cohesionModels::hertzDMT
    Foam::PairSpringSliderDashpot
    Foam::PairCollision
    Foam::ContactCounter
    doc/pair-hertz-dmt.md

\*---------------------------------------------------------------------------*/

#ifndef PairHertzDMT_H
#define PairHertzDMT_H

#include "PairModel.H"
#include "CollisionRecordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class PairHertzDMT Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class PairHertzDMT
:
    public PairModel<CloudType>
{
public:

    // Static data

        //- Hertz's duration of a whole impact over (m*^2/(r* E*^2 v))^(1/5):
        //  2 (15/16)^(2/5) (2/5) B(2/5, 1/2)
        static const scalar hertzDurationCoeff;


private:

    // Private data

        //- Dry head-on restitution [-]
        scalar e_;

        //- Coulomb friction coefficient [-]
        scalar mu_;

        //- Hamaker constant [J]
        scalar A_;

        //- Surface separation at contact [m]
        scalar Dc_;

        //- Steps per contact time scale
        scalar collisionResolutionSteps_;

        //- Collide parcels as spheres of their particles' summed volume
        bool useEquivalentSize_;

        //- Volume factor of the equivalent size
        scalar volumeFactor_;

        //- Effective Young's modulus E/(2 (1 - nu^2)) [Pa]
        scalar EEff_;

        //- Effective shear modulus G/(2 (2 - nu)) [Pa]
        scalar GEff_;

        //- Tsuji's damping coefficient of the restitution e [-]
        scalar alpha_;

        //- The Tabor parameter has been logged
        mutable bool taborReported_;


    // Private Member Functions

        //- Log the Tabor parameter of the cloud's largest parcels, with a
        //  warning outside DMT's range, once there are parcels
        void reportTabor() const;

        //- Diameter a parcel collides with [m]
        scalar collisionDiameter
        (
            const typename CloudType::parcelType& p
        ) const;


public:

    //- Runtime type information
    TypeName("hertzDMT");


    // Constructors

        //- Construct from the pairCollision dictionary
        PairHertzDMT(const dictionary& dict, CloudType& cloud);


    //- Destructor
    virtual ~PairHertzDMT() = default;


    // Member Functions

        //- Tsuji's damping coefficient [-]
        scalar alpha() const
        {
            return alpha_;
        }

        //- Adhesion force of a pair of effective radius rEff [N]
        scalar adhesionForce(const scalar rEff) const;

        //- Hertz's duration of an impact at normal speed v [m/s] of a pair
        //  with mEff^2/rEff = m2OverR [kg^2/m]
        scalar hertzDuration(const scalar m2OverR, const scalar v) const;

        //- Half the period of a bonded pair's small oscillations about its
        //  rest overlap, for a pair with mEff^3/rEff^2 = m3OverR2 [kg^3/m^2];
        //  VGREAT without adhesion
        scalar bondedHalfPeriod(const scalar m3OverR2) const;

        //- The pair model limits the step
        virtual bool controlsTimestep() const
        {
            return true;
        }

        //- Sub-cycles of the step that resolve the shortest contact time
        //  scale of the cloud in collisionResolutionSteps steps
        virtual label nSubCycles() const;

        //- Add the contact forces and torques of a pair
        virtual void evaluatePair
        (
            typename CloudType::parcelType& pA,
            typename CloudType::parcelType& pB
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "PairHertzDMT.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
