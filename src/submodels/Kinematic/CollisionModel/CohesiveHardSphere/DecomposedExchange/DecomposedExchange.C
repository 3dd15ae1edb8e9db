/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "DecomposedExchange.H"
#include "sphereStreams.H"
#include "PstreamBuffers.H"
#include "HashTable.H"
#include "HashSet.H"
#include "profiling.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::DecomposedExchange<CloudType>::DecomposedExchange
(
    CloudType& cloud,
    const periodicTranslations& periods
)
:
    cloud_(cloud),
    periods_(periods),
    seenKeys_(),
    seenAt_(),
    exported_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::DecomposedExchange<CloudType>::referParticles
(
    InteractionLists<parcelType>& il,
    const stepSpheres& spheres
)
{
    const globalIndexAndTransform& transforms =
        cloud_.mesh().globalData().globalTransforms();

    // This processor's particles that InteractionLists sends anywhere
    boolList sent(cloud_.mesh().nCells(), false);
    for (const labelPair& ciat : il.cellIndexAndTransformToDistribute())
    {
        sent[transforms.index(ciat)] = true;
    }
    exported_.clear();
    forAll(spheres.cellOf, i)
    {
        if (sent[spheres.cellOf[i]])
        {
            exported_.append(i);
        }
    }

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    const label startOfRequests = Pstream::nRequests();
    il.sendReferredData(cloud_.cellOccupancy(), pBufs);
    il.receiveReferredData(pBufs, startOfRequests);

    seenKeys_.clear();
    seenAt_.clear();
    for (const IDLList<parcelType>& refCell : il.referredParticles())
    {
        for (const parcelType& q : refCell)
        {
            seenKeys_.append(labelPair(q.origProc(), q.origId()));
            seenAt_.append(q.position());
        }
    }
}


template<class CloudType>
void Foam::DecomposedExchange<CloudType>::gatherSpheres
(
    const label nSpheres,
    stepSpheres& spheres,
    wallInteraction* handOff
)
{
    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    {
        UOPstream os(Pstream::masterNo(), pBufs);
        writeSpheres(os, spheres.spheres);
        os  << spheres.keys << spheres.xEnd << spheres.cellOf
            << spheres.appeared << exported_ << seenKeys_ << seenAt_;
        if (handOff)
        {
            os  << handOff->keys() << handOff->fractions()
                << handOff->points() << handOff->normals();
            handOff->clearHits();
        }
        else
        {
            os  << List<labelPair>() << scalarList() << pointField()
                << vectorField();
        }
    }
    pBufs.finishedSends();

    if (!Pstream::master())
    {
        return;
    }

    const label nProcs = Pstream::nProcs();
    spheres.clear(nSpheres);
    spheres.offsets.setSize(nProcs + 1);

    // A referred particle is one that some processor exported, seen either
    // directly (across a processor patch) or as a periodic image
    typedef HashTable<label, labelPair, labelPair::Hash<>> keyTable;
    keyTable exportedIndex;
    List<List<labelPair>> seenKeys(nProcs);
    List<List<point>> seenAt(nProcs);
    DynamicList<labelPair> hitKeys;
    DynamicList<scalar> hitFractions;
    DynamicList<point> hitPoints;
    DynamicList<vector> hitNormals;

    for (label proci = 0; proci < nProcs; ++proci)
    {
        UIPstream is(proci, pBufs);
        const label offset = spheres.spheres.size();
        spheres.offsets[proci] = offset;

        readSpheres(is, spheres.spheres);
        const List<labelPair> keys(is);
        const List<point> xEnd(is);
        const labelList cellOf(is);
        const scalarList appeared(is);
        const labelList exported(is);
        is  >> seenKeys[proci] >> seenAt[proci];
        hitKeys.append(List<labelPair>(is));
        hitFractions.append(scalarList(is));
        hitPoints.append(pointField(is));
        hitNormals.append(vectorField(is));

        spheres.keys.append(keys);
        spheres.xEnd.append(xEnd);
        spheres.cellOf.append(cellOf);
        spheres.appeared.append(appeared);
        spheres.procOf.resize(spheres.spheres.size(), proci);
        for (const label i : exported)
        {
            exportedIndex.set(keys[i], offset + i);
        }
    }
    spheres.offsets[nProcs] = spheres.spheres.size();

    spheres.unMirror
    (
        hitKeys,
        hitFractions,
        hitPoints,
        hitNormals,
        cloud_.solution().trackTime()
    );

    const List<vector>& translations = periods_.translations();
    HashSet<labelPair, labelPair::Hash<>> imaged;
    forAll(seenKeys, proci)
    {
        forAll(seenKeys[proci], k)
        {
            const label i = exportedIndex.lookup(seenKeys[proci][k], -1);
            if (i < 0)
            {
                FatalErrorInFunction
                    << "Particle " << seenKeys[proci][k] << " referred to"
                    << " processor " << proci << " was sent by none"
                    << exit(FatalError);
            }

            // The period the copy is seen across, none for a direct one
            const vector shift(seenAt[proci][k] - spheres.xEnd[i]);
            label nearest = -1;
            scalar distance = mag(shift);
            forAll(translations, t)
            {
                const scalar d = mag(shift - translations[t]);
                if (d < distance)
                {
                    nearest = t;
                    distance = d;
                }
            }
            if (nearest < 0)
            {
                continue;
            }
            if (distance > 1e-6*mag(translations[nearest]))
            {
                FatalErrorInFunction
                    << "Particle " << seenKeys[proci][k] << " referred to"
                    << " processor " << proci << " at "
                    << seenAt[proci][k] << " is no periodic image of its"
                    << " position " << spheres.xEnd[i] << exit(FatalError);
            }
            if (imaged.insert(labelPair(i, nearest)))
            {
                spheres.images.append
                (
                    stepCollisions::image{i, translations[nearest]}
                );
            }
        }
    }
}


template<class CloudType>
void Foam::DecomposedExchange<CloudType>::scatterOutcomes
(
    List<stepOutcome>& outcomes
)
{
    addProfiling(scatter, "cohesiveHardSphere::scatter");

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    if (Pstream::master())
    {
        forAll(outcomes, proci)
        {
            const stepOutcome& o = outcomes[proci];
            UOPstream os(proci, pBufs);
            os  << o.removed << o.moved << o.U << o.omega << o.displacement;
            writeSpheres(os, o.agglomerates);
            os  << o.parent << o.toCentre;
        }
    }
    pBufs.finishedSends();

    stepOutcome& o = outcomes[Pstream::myProcNo()];
    o.clear();
    UIPstream is(Pstream::masterNo(), pBufs);
    is  >> o.removed >> o.moved >> o.U >> o.omega >> o.displacement;
    readSpheres(is, o.agglomerates);
    is  >> o.parent >> o.toCentre;
}


// ************************************************************************* //
