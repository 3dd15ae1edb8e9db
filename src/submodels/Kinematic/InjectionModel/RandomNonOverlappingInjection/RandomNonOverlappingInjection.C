/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "RandomNonOverlappingInjection.H"
#include "coeffReaders.H"
#include "periodicTranslations.H"
#include "meshWallFaces.H"
#include "treeDataFace.H"
#include "indexedOctree.H"
#include "treeDataCell.H"
#include "Random.H"
#include "mathematicalConstants.H"

#include <unordered_map>

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

template<class CloudType>
void Foam::RandomNonOverlappingInjection<CloudType>::place()
{
    const polyMesh& mesh = this->owner().mesh();
    const periodicTranslations locator(mesh);

    // Every processor draws the same candidates in the whole mesh's box and
    // decides them alike, from its own cells and walls and the others'
    const treeBoundBox bb(boundBox(mesh.points(), true));
    treeBoundBox treeBb(mesh.bounds());
    treeBb.inflate(1e-4);
    const indexedOctree<treeDataFace> walls
    (
        // Wall faces, to keep particles clear of them
        treeDataFace(false, mesh, meshWallFaces(mesh)),
        treeBb,
        8,
        10,
        3.0
    );

    // Reduced dimensions: the particles lie in the mid-plane
    const Vector<label>& solutionD = mesh.solutionD();
    const point mid(bb.midpoint());

    // Placed particles by bins of the largest reach. Not sweptBoxGrid: its
    // bins follow a set of boxes known at once, while placement adds one
    // particle at a time, each tested against those placed before it
    const scalar reach = 2*max(diameters_)/2 + minGap_;
    const point origin(bb.min());
    auto binOf = [&](const point& p, const label di, const label dj, const label dk)
    {
        const label i = label(std::floor((p.x() - origin.x())/reach)) + di;
        const label j = label(std::floor((p.y() - origin.y())/reach)) + dj;
        const label k = label(std::floor((p.z() - origin.z())/reach)) + dk;
        return (int64_t(i)*2000003 + j)*2000003 + k;
    };
    std::unordered_map<int64_t, DynamicList<label>> bins;

    List<vector> shifts(1, Zero);
    shifts.append(locator.translations());

    const label maxTries = 1000;

    forAll(positions_, parceli)
    {
        const scalar r = diameters_[parceli]/2;
        bool placed = false;

        for (label tryi = 0; tryi < maxTries && !placed; ++tryi)
        {
            point p(bb.min() + cmptMultiply(bb.span(), rnd_.sample01<vector>()));
            for (direction d = 0; d < vector::nComponents; ++d)
            {
                if (solutionD[d] < 0)
                {
                    p[d] = mid[d];
                }
            }

            if
            (
                !returnReduce(mesh.cellTree().findInside(p) >= 0, orOp<bool>())
             || returnReduce
                (
                    walls.findNearest(p, sqr(r + minGap_)).hit(),
                    orOp<bool>()
                )
            )
            {
                continue;
            }

            bool clear = true;
            for (const vector& shift : shifts)
            {
                const point q(p + shift);
                for (label di = -1; di <= 1 && clear; ++di)
                for (label dj = -1; dj <= 1 && clear; ++dj)
                for (label dk = -1; dk <= 1 && clear; ++dk)
                {
                    const auto bin = bins.find(binOf(q, di, dj, dk));
                    if (bin == bins.end())
                    {
                        continue;
                    }
                    for (const label j : bin->second)
                    {
                        const scalar contact =
                            r + diameters_[j]/2 + minGap_;
                        if (magSqr(positions_[j] - q) < sqr(contact))
                        {
                            clear = false;
                            break;
                        }
                    }
                }
            }

            if (clear)
            {
                positions_[parceli] = p;
                bins[binOf(p, 0, 0, 0)].append(parceli);
                placed = true;
            }
        }

        if (!placed)
        {
            FatalIOErrorInFunction(this->coeffDict())
                << "Placed only " << parceli << " of nParticles = "
                << nParticles_ << " without overlap after " << maxTries
                << " tries for the next: too dense for random placement"
                << " (lower nParticles, the diameters or minGap)" << nl
                << exit(FatalIOError);
        }

        this->findCellAtPosition
        (
            cells_[parceli],
            tetFaces_[parceli],
            tetPts_[parceli],
            positions_[parceli]
        );
    }
}


// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

template<class CloudType>
const Foam::Enum
<
    typename Foam::RandomNonOverlappingInjection<CloudType>::startVelocity
>
Foam::RandomNonOverlappingInjection<CloudType>::startVelocityNames
({
    {startVelocity::zero, "zero"},
    {startVelocity::fluid, "fluid"},
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::RandomNonOverlappingInjection<CloudType>::RandomNonOverlappingInjection
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    InjectionModel<CloudType>(dict, owner, modelName, typeName),
    nParticles_(this->coeffDict().template get<label>("nParticles")),
    seed_(this->coeffDict().template get<label>("seed")),
    rnd_(seed_),
    velocity_
    (
        coeffReaders::getChoice
        (
            this->coeffDict(),
            "velocity",
            startVelocityNames
        )
    ),
    minGap_
    (
        coeffReaders::getScalarOrDefault
        (
            this->coeffDict(),
            "minGap",
            0,
            coeffReaders::atLeast(0)
        )
    ),
    diameters_(),
    positions_(),
    cells_(),
    tetFaces_(),
    tetPts_()
{
    if (nParticles_ < 1)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "Bad value of keyword 'nParticles': nParticles = "
            << nParticles_ << " must be >= 1" << nl << exit(FatalIOError);
    }
    autoPtr<distributionModel> sizes
    (
        distributionModel::New
        (
            this->coeffDict().subDict("sizeDistribution"),
            rnd_
        )
    );
    diameters_.setSize(nParticles_);
    for (scalar& d : diameters_)
    {
        d = sizes->sample();
    }
    positions_.setSize(nParticles_);
    cells_.setSize(nParticles_, -1);
    tetFaces_.setSize(nParticles_, -1);
    tetPts_.setSize(nParticles_, -1);

    // Only a run that will inject needs the positions
    if (owner.db().time().value() <= this->SOI_)
    {
        place();
    }

    this->volumeTotal_ =
        constant::mathematical::pi/6*sum(pow3(diameters_));
}


template<class CloudType>
Foam::RandomNonOverlappingInjection<CloudType>::RandomNonOverlappingInjection
(
    const RandomNonOverlappingInjection<CloudType>& im
)
:
    InjectionModel<CloudType>(im),
    nParticles_(im.nParticles_),
    seed_(im.seed_),
    rnd_(im.rnd_),
    velocity_(im.velocity_),
    minGap_(im.minGap_),
    diameters_(im.diameters_),
    positions_(im.positions_),
    cells_(im.cells_),
    tetFaces_(im.tetFaces_),
    tetPts_(im.tetPts_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::RandomNonOverlappingInjection<CloudType>::timeEnd() const
{
    // Instantaneous, with a finite interval as ManualInjection has
    return ROOTVSMALL;
}


template<class CloudType>
Foam::label Foam::RandomNonOverlappingInjection<CloudType>::parcelsToInject
(
    const scalar time0,
    const scalar time1
)
{
    return (0 >= time0 && 0 < time1) ? nParticles_ : 0;
}


template<class CloudType>
Foam::scalar Foam::RandomNonOverlappingInjection<CloudType>::volumeToInject
(
    const scalar time0,
    const scalar time1
)
{
    return (0 >= time0 && 0 < time1) ? this->volumeTotal_ : 0;
}


template<class CloudType>
void Foam::RandomNonOverlappingInjection<CloudType>::setPositionAndCell
(
    const label parcelI,
    const label,
    const scalar,
    vector& position,
    label& cellOwner,
    label& tetFacei,
    label& tetPti
)
{
    position = positions_[parcelI];
    cellOwner = cells_[parcelI];
    tetFacei = tetFaces_[parcelI];
    tetPti = tetPts_[parcelI];
}


template<class CloudType>
void Foam::RandomNonOverlappingInjection<CloudType>::setProperties
(
    const label parcelI,
    const label,
    const scalar,
    typename CloudType::parcelType& parcel
)
{
    parcel.d() = diameters_[parcelI];
    parcel.U() =
        velocity_ == startVelocity::fluid
      ? this->owner().U()[parcel.cell()]
      : Zero;
}


// ************************************************************************* //
