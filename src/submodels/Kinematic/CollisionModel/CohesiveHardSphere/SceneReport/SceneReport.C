/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "SceneReport.H"
#include "gaussGrad.H"
#include "linear.H"
#include "OFstream.H"
#include "Switch.H"
#include "OStringStream.H"
#include "mathematicalConstants.H"
#include "coeffReaders.H"

// * * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * //

template<class CloudType>
const Foam::Enum
<
    typename Foam::SceneReport<CloudType>::invalidSceneAction
>
Foam::SceneReport<CloudType>::invalidSceneActionNames
({
    { invalidSceneAction::warn, "warn" },
    { invalidSceneAction::stop, "stop" },
});


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

template<class CloudType>
void Foam::SceneReport<CloudType>::say
(
    const char* what,
    const scalar value,
    const char* unit,
    const std::string& verdict
)
{
    // Four digits: the log reads as a table, the file keeps them all
    OStringStream number;
    number.precision(4);
    number<< value;
    Info<< "    cohesiveHardSphere scene: " << what << ' '
        << number.str().c_str() << ' ' << unit << ": " << verdict.c_str()
        << endl;
}


template<class CloudType>
void Foam::SceneReport<CloudType>::describe(const scalar deltaT)
{
    using constant::mathematical::pi;

    const fvMesh& mesh = cloud_.mesh();

    scalar n = 0;
    scalar sumD = 0;
    scalar volume = 0;
    scalar area = 0;
    scalar mass = 0;
    for (const parcelType& p : cloud_)
    {
        const scalar d = p.d();
        n += p.nParticle();
        sumD += p.nParticle()*d;
        volume += p.nParticle()*pi/6*pow3(d);
        area += p.nParticle()*pi/4*sqr(d);
        mass += p.nParticle()*p.mass();
    }
    for (scalar* s : {&n, &sumD, &volume, &area, &mass})
    {
        reduce(*s, sumOp<scalar>());
    }
    const scalar d = sumD/n;
    const scalar rhoP = mass/volume;

    const scalar V = gSum(mesh.V());
    const scalar rhoF = gSum(cloud_.rho().primitiveField()*mesh.V())/V;
    const scalar mu = gSum(cloud_.mu().primitiveField()*mesh.V())/V;

    // A 2-D mesh is one cell deep in its empty direction
    scalar depth = -1;
    forAll(mesh.solutionD(), dir)
    {
        if (mesh.solutionD()[dir] < 0)
        {
            depth = mesh.bounds().span()[dir];
        }
    }

    const scalar phi = volume/V;
    const scalar loading = mass/(rhoF*V);
    const scalar tauP = rhoP*sqr(d)/(18*mu);
    // Gauss linear whatever the case's schemes, which may name none
    const scalar shear = gMax
    (
        sqrt(2.0)*mag
        (
            symm(fv::gaussGrad<vector>::gradf(linearInterpolate(cloud_.U()), "gradU"))
        )().primitiveField()
    );

    mEff_ = 0.5*mass/n;
    rEff_ = 0.25*d;
    const scalar vCrit = law_.criticalSpeed(mEff_, rEff_);
    const scalar tabor = law_.cohesion().taborParameter(rEff_);

    const dictionary& cp = cloud_.constProps().dict();
    EEff_ = 0;
    if (cp.found("youngsModulus") && cp.found("poissonsRatio"))
    {
        // Checked as the laws check them: the Hertz time divides by E*
        EEff_ = cohesionModel::effectiveModulus
        (
            coeffReaders::getScalar
            (
                cp, "youngsModulus", cohesionModel::youngsModulusRange()
            ),
            coeffReaders::getScalar
            (
                cp, "poissonsRatio", coeffReaders::open(-1, 0.5)
            )
        );
    }

    const bool coupled = cloud_.solution().coupled();

    scene_.clear();
    scene_.add("particles", n);
    scene_.add("meanDiameter", d);
    scene_.add("particleDensity", rhoP);
    scene_.add("fluidDensity", rhoF);
    scene_.add("fluidViscosity", mu);
    scene_.add("meshVolume", V);
    scene_.add("meshDepth", depth);
    scene_.add("volumeFraction", phi);
    scene_.add("massLoading", loading);
    scene_.add("coupled", Switch(coupled));
    scene_.add("relaxationTime", tauP);
    scene_.add("maxShearRate", shear);
    scene_.add("stokesNumber", tauP*shear);
    scene_.add("deltaTOverRelaxationTime", deltaT/tauP);
    scene_.add("criticalSpeed", vCrit);
    // Touching spheres in simple shear approach at most at 45 degrees
    const scalar shearApproach = 0.5*shear*d;
    scene_.add("shearApproachSpeed", shearApproach);
    scene_.add("taborParameter", tabor);

    Info<< "    cohesiveHardSphere scene: " << n << " particles of mean"
        << " diameter " << d << " m and density " << rhoP << " kg/m3 in "
        << (depth > 0 ? "a 2-D mesh" : "a 3-D mesh") << " of " << V << " m3";
    if (depth > 0)
    {
        Info<< " (" << depth << " m deep)";
    }
    Info<< ", fluid " << rhoF << " kg/m3, " << mu << " Pa s" << endl;

    say
    (
        "volume fraction", phi, "",
        phi < 1e-6 ? "collisions and coupling negligible (Elghobashi)"
      : phi < 1e-3 ? "collisions rare, two-way coupling matters (Elghobashi)"
      : "collisions matter: four-way coupling (Elghobashi)"
    );
    if (depth > 0)
    {
        say
        (
            "area fraction in the plane", area*depth/V, "",
            "the spheres of a 2-D mesh collide in its mid-plane"
        );
        say
        (
            "mass loading over one diameter", mass*depth/(rhoF*V*d), "",
            "the loading a slab of fluid one particle deep would carry"
        );
    }
    say
    (
        "mass loading", loading, "",
        loading <= maxOneWayLoading
      ? "one-way coupling holds"
      : coupled ? "two-way coupling needed, and on"
      : "two-way coupling needed (this cloud is one-way)"
    );
    say
    (
        "Stokes number on the largest shear", tauP*shear, "",
        shear == 0 ? "no shear in the flow"
      : tauP*shear < 0.1 ? "the particles follow the flow"
      : tauP*shear < 10 ? "the particles lag the flow"
      : "the particles cross the flow ballistically"
    );
    say
    (
        "deltaT/relaxation time", deltaT/tauP, "",
        deltaT/tauP <= maxStepOverRelaxation
      ? "straight paths within a step hold"
      : "the paths bend within a step: reduce deltaT"
    );
    say
    (
        "critical sticking speed", vCrit, "m/s",
        shear == 0 ? "no shear in the flow to compare with"
      : vCrit > shearApproach
      ? "above the shear's approach speed: shear-driven pairs stick"
      : "below the shear's approach speed: shear-driven pairs bounce"
    );
    if (tabor >= 0)
    {
        say
        (
            "Tabor parameter", tabor, "",
            tabor <= cohesionModel::maxDMTTabor
          ? "rigid (DMT) adhesion holds: cohesion hertzDMT"
          : tabor < cohesionModel::minJKRTabor
          ? "between DMT and JKR (Maugis): hertzDMT and hertzJKR approximate"
          : "adhesion deforms the contact (JKR): cohesion hertzJKR"
        );
    }

    if (!coupled && loading > maxOneWayLoading)
    {
        WarningInFunction
            << "One-way coupling at a mass loading of " << loading
            << " (above " << maxOneWayLoading << "): the particles would slow"
            << " the flow. Run two-way coupled (DPMFoam, coupled true)."
            << endl;
    }
    if (deltaT/tauP > maxStepOverRelaxation)
    {
        WarningInFunction
            << "deltaT is " << deltaT/tauP << " particle relaxation times"
            << " (above " << maxStepOverRelaxation << "): the straight paths"
            << " the collisions are found on are first order in it."
            << " Reduce deltaT." << endl;
    }
    const bool deforming = law_.cohesion().deformingAdhesion();
    if (!deforming && tabor > cohesionModel::maxDMTTabor)
    {
        WarningInFunction
            << "Tabor parameter " << tabor << " (above "
            << cohesionModel::maxDMTTabor
            << "): the contact deforms under adhesion, outside the range of"
            << " the rigid (DMT) adhesion of cohesion "
            << law_.cohesion().type() << " (above "
            << cohesionModel::minJKRTabor << ": cohesion hertzJKR)." << endl;
    }
    if (deforming && tabor >= 0 && tabor < cohesionModel::minJKRTabor)
    {
        WarningInFunction
            << "Tabor parameter " << tabor << " (below "
            << cohesionModel::minJKRTabor
            << "): the contact is stiffer than JKR's, outside the range of"
            << " the deforming (JKR) adhesion of cohesion "
            << law_.cohesion().type() << " (below "
            << cohesionModel::maxDMTTabor << ": cohesion hertzDMT)." << endl;
    }
}


template<class CloudType>
Foam::dictionary Foam::SceneReport<CloudType>::measured() const
{
    dictionary dict;
    dict.add("steps", steps_);
    dict.add("collisions", collisions_);
    dict.add("agglomerations", agglomerations_);
    dict.add("cappedContacts", capped_);
    dict.add("initialOverlaps", initialOverlaps_);

    const scalar perParticleStep =
        particleSteps_ > 0 ? 2*collisions_/particleSteps_ : 0;
    dict.add("collisionsPerParticleStep", perParticleStep);

    // Times are -1 while not measured
    scalar freeTime = -1;
    scalar approach = 0;
    scalar contactTime = -1;
    if (collisions_)
    {
        freeTime = particleTime_/(2*collisions_);
        approach = approachSpeed_/collisions_;
        contactTime = hertzTime(approach);
    }
    dict.add("meanFreeTime", freeTime);
    dict.add("meanApproachSpeed", approach);
    dict.add("collisionsBelowCriticalSpeed", belowCritical_);
    dict.add
    (
        "shareBelowCriticalSpeed",
        collisions_ ? scalar(belowCritical_)/collisions_ : scalar(-1)
    );
    dict.add("contactTime", contactTime);
    dict.add
    (
        "contactOverFreeTime",
        contactTime > 0 ? contactTime/freeTime : scalar(-1)
    );
    dict.add("contactVerdictStep", contactVerdictStep_);
    dict.add("collapseStep", collapseStep_);
    return dict;
}


template<class CloudType>
Foam::scalar Foam::SceneReport<CloudType>::hertzTime
(
    const scalar approach
) const
{
    if (EEff_ > 0 && approach > 0)
    {
        return 2.87*pow(sqr(mEff_)/(sqr(EEff_)*rEff_*approach), 0.2);
    }
    return -1;
}


template<class CloudType>
void Foam::SceneReport<CloudType>::judge
(
    const label capped,
    const fileName& file
)
{
    if (contactVerdictStep_ < 0 && blockCollisions_ >= minVerdictCollisions)
    {
        const scalar ratio =
            hertzTime(blockApproach_/blockCollisions_)
           *2*blockCollisions_/blockTime_;
        if (ratio > maxContactOverFreeTime)
        {
            contactVerdictStep_ = steps_;
            OStringStream why;
            why.precision(4);
            why << "the Hertz contact time is " << ratio << " of the mean"
                << " free time over the last " << blockSteps_ << " steps ("
                << blockCollisions_ << " collisions; above "
                << maxContactOverFreeTime << "): contacts overlap in time,"
                << " and the hard sphere's binary, instantaneous collisions"
                << " do not describe them";
            invalid(why.str(), file);
        }
    }
    if
    (
        blockCollisions_ >= minVerdictCollisions
     || blockSteps_ >= maxVerdictSteps
    )
    {
        blockSteps_ = 0;
        blockCollisions_ = 0;
        blockTime_ = 0;
        blockApproach_ = 0;
    }
    if (collapseStep_ < 0 && capped)
    {
        collapseStep_ = steps_;
        OStringStream why;
        why.precision(4);
        why << capped << " contacts were skipped in this step at the cap of "
            << maxCollisions_ << " collisions per"
            << " particle and step: an inelastic collapse, persistent"
            << " contacts that the hard sphere collides without end";
        invalid(why.str(), file);
    }
}


template<class CloudType>
void Foam::SceneReport<CloudType>::invalid
(
    const std::string& why,
    const fileName& file
) const
{
    const Time& time = cloud_.db().time();
    if (onInvalid_ == invalidSceneAction::stop)
    {
        write(file, false);
        FatalErrorInFunction
            << "At step " << steps_ << " of this run (t = " << time.timeName()
            << " s) " << why.c_str() << ". The scene needs a soft sphere"
            << " (collisionModel pairCollision). onInvalidScene stop: the"
            << " run stops here, its scene report written to " << file
            << " (onInvalidScene warn carries on)." << nl
            << exit(FatalError);
    }
    WarningInFunction
        << "From step " << steps_ << " of this run (t = " << time.timeName()
        << " s) " << why.c_str() << ". The scene needs a soft sphere"
        << " (collisionModel pairCollision); onInvalidScene stop would stop"
        << " the run here." << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::SceneReport<CloudType>::SceneReport
(
    const CloudType& cloud,
    const cohesiveHardSphereLaw& law,
    const dictionary& coeffs,
    const label maxCollisions
)
:
    cloud_(cloud),
    law_(law),
    onInvalid_
    (
        coeffReaders::getChoiceOrDefault
        (
            coeffs,
            "onInvalidScene",
            invalidSceneActionNames,
            invalidSceneAction::warn
        )
    ),
    maxCollisions_(maxCollisions),
    scene_(),
    mEff_(0),
    rEff_(0),
    EEff_(0),
    steps_(0),
    particleSteps_(0),
    particleTime_(0),
    collisions_(0),
    agglomerations_(0),
    capped_(0),
    initialOverlaps_(0),
    approachSpeed_(0),
    belowCritical_(0),
    blockSteps_(0),
    blockCollisions_(0),
    blockTime_(0),
    blockApproach_(0),
    contactVerdictStep_(-1),
    collapseStep_(-1)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::SceneReport<CloudType>::begin
(
    const label nParcels,
    const scalar deltaT
)
{
    if (scene_.empty() && nParcels > 0)
    {
        describe(deltaT);
    }
}


template<class CloudType>
void Foam::SceneReport<CloudType>::step
(
    const stepCollisions::counts& counts,
    const label nParcels,
    const scalar deltaT,
    const fileName& file
)
{
    ++blockSteps_;
    blockCollisions_ += counts.collisions;
    blockTime_ += nParcels*deltaT;
    blockApproach_ += counts.approachSpeed;

    ++steps_;
    particleSteps_ += nParcels;
    particleTime_ += nParcels*deltaT;
    collisions_ += counts.collisions;
    agglomerations_ += counts.agglomerations;
    capped_ += counts.capped;
    initialOverlaps_ += counts.initialOverlaps;
    approachSpeed_ += counts.approachSpeed;
    belowCritical_ += counts.belowCritical;

    if (!scene_.empty())
    {
        judge(counts.capped, file);
    }
}


template<class CloudType>
void Foam::SceneReport<CloudType>::write
(
    const fileName& file,
    const bool atEnd
) const
{
    if (scene_.empty())
    {
        return;
    }

    const dictionary m(measured());
    const scalar perStep = m.get<scalar>("collisionsPerParticleStep");
    const scalar ratio = m.get<scalar>("contactOverFreeTime");

    Info<< "    cohesiveHardSphere scene, measured over " << steps_
        << " steps: " << collisions_ << " collisions, "
        << agglomerations_ << " agglomerations" << endl;
    say
    (
        "collisions per particle per step", perStep, "",
        capped_ ? "capped contacts: inelastic collapse"
      : perStep < 1 ? "no collapse" : "many per step: dense or collapsing"
    );
    say
    (
        "pairs overlapping where they started", initialOverlaps_, "",
        initialOverlaps_
      ? "a set-up that does not keep particles apart (initialOverlaps)"
      : "none"
    );
    say
    (
        "mean free time", m.get<scalar>("meanFreeTime"), "s",
        "time between a particle's collisions (-1: none yet)"
    );
    const scalar approach = m.get<scalar>("meanApproachSpeed");
    const scalar vCrit = scene_.get<scalar>("criticalSpeed");
    say
    (
        "mean normal approach speed", approach, "m/s",
        !collisions_ ? "no collision yet"
      : approach < vCrit
      ? "below the critical sticking speed: cohesion decides most collisions"
      : "above the critical sticking speed: the slower collisions stick"
    );
    const scalar slowShare = m.get<scalar>("shareBelowCriticalSpeed");
    say
    (
        "share of collisions below the critical speed", slowShare, "",
        !collisions_ ? "no collision yet (-1)"
      : belowCritical_ == 0
      ? "none slow enough to stick: no agglomerate forms (cohesion only"
        " slows the rebounds)"
      : "these stick (agglomerate, with agglomeration on): the share that"
        " cohesion decides"
    );
    say
    (
        "Hertz contact time over mean free time", ratio, "",
        ratio < 0 ? "not measured (no collision, or no youngsModulus)"
      : ratio <= maxContactOverFreeTime
      ? "binary, instantaneous collisions: the hard sphere holds"
      : "contacts overlap in time: a soft sphere (pairCollision) is needed"
    );

    if (atEnd)
    {
        if (ratio > maxContactOverFreeTime)
        {
            WarningInFunction
                << "The Hertz contact time is " << ratio << " of the mean"
                << " free time (above " << maxContactOverFreeTime << "):"
                << " contacts overlap in time, and the hard sphere's binary,"
                << " instantaneous collisions do not describe them." << endl;
        }
        if (capped_)
        {
            WarningInFunction
                << capped_ << " contacts were skipped at the cap of "
                << maxCollisions_ << " collisions"
                << " per particle and step: an inelastic collapse." << endl;
        }
        if (initialOverlaps_)
        {
            WarningInFunction
                << initialOverlaps_ << " pairs of particles overlapped where"
                << " they started (initialOverlaps): a set-up that does not"
                << " keep particles apart." << endl;
        }
    }

    if (Pstream::master())
    {
        OFstream os(file);
        IOobject::writeBanner(os)
            << "// cohesiveHardSphere: what the scene needs of its models"
            << nl << nl;
        os.beginBlock("scene");
        scene_.write(os, false);
        os.endBlock();
        os.beginBlock("measured");
        m.write(os, false);
        os.endBlock();
    }
}


// ************************************************************************* //
