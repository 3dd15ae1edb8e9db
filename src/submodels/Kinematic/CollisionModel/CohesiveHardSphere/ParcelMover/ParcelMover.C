/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "ParcelMover.H"
#include "coupledPolyPatch.H"
#include "processorPolyPatch.H"
#include "PstreamBuffers.H"
#include "IDLList.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::ParcelMover<CloudType>::ParcelMover(CloudType& cloud)
:
    cloud_(cloud),
    parcels_(),
    displacements_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::ParcelMover<CloudType>::add
(
    parcelType& p,
    const vector& displacement
)
{
    parcels_.append(&p);
    displacements_.append(displacement);
}


template<class CloudType>
Foam::label Foam::ParcelMover<CloudType>::move()
{
    if (!returnReduce(parcels_.size(), sumOp<label>()))
    {
        return 0;
    }

    const polyMesh& mesh = cloud_.pMesh();
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    const globalMeshData& pData = mesh.globalData();
    const labelList& procPatches = pData.processorPatches();
    const labelList& procPatchNeighbours = pData.processorPatchNeighbours();
    const labelList& neighbourProcs = pData[Pstream::myProcNo()];

    labelList neighbourIndex(Pstream::nProcs(), label(-1));
    forAll(neighbourProcs, i)
    {
        neighbourIndex[neighbourProcs[i]] = i;
    }

    // Tracking data (interpolators of the fluid) only for a parcel that
    // reaches a face: most corrections end in the cell they start in. Made
    // collectively in a decomposed run, where interpolation is collective.
    autoPtr<typename parcelType::trackingData> tdPtr;
    auto trackingData = [&]() -> typename parcelType::trackingData&
    {
        if (!tdPtr.valid())
        {
            tdPtr.reset(new typename parcelType::trackingData(cloud_));
        }
        return *tdPtr;
    };
    if (Pstream::parRun())
    {
        trackingData();
    }
    label stopped = 0;

    while (true)
    {
        // For each neighbour: parcels, the patch they arrive through, and
        // what is left of their displacements
        List<IDLList<parcelType>> sendParcels(neighbourProcs.size());
        List<DynamicList<label>> sendPatches(neighbourProcs.size());
        List<DynamicList<vector>> sendDisplacements(neighbourProcs.size());

        forAll(parcels_, k)
        {
            parcelType& p = *parcels_[k];
            const vector& D = displacements_[k];

            // Fraction of D still to go; the step fraction is left alone
            scalar f = 1;
            bool switchProcessor = false;
            while (f > 0 && !switchProcessor)
            {
                f *= p.trackToFace(f*D, 0);

                if (!p.onFace())
                {
                    break;
                }
                if
                (
                    p.onBoundaryFace()
                 && !isA<coupledPolyPatch>(pbm[p.patch()])
                )
                {
                    ++stopped;
                    break;
                }
                typename parcelType::trackingData& td = trackingData();
                td.keepParticle = true;
                td.switchProcessor = false;
                p.hitFace(D, cloud_, td);
                switchProcessor = td.switchProcessor;
            }

            if (switchProcessor)
            {
                const label patchi = p.patch();
                const label n = neighbourIndex
                [
                    refCast<const processorPolyPatch>(pbm[patchi])
                   .neighbProcNo()
                ];

                p.prepareForParallelTransfer();
                sendParcels[n].append(cloud_.remove(&p));
                sendPatches[n].append(procPatchNeighbours[patchi]);
                sendDisplacements[n].append(f*D);
            }
        }

        parcels_.clear();
        displacements_.clear();

        if (!Pstream::parRun())
        {
            break;
        }

        PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
        forAll(sendParcels, i)
        {
            if (sendParcels[i].size())
            {
                UOPstream os(neighbourProcs[i], pBufs);
                os  << sendPatches[i] << sendDisplacements[i]
                    << sendParcels[i];
            }
        }

        labelList nBytes(Pstream::nProcs());
        pBufs.finishedSends(nBytes);

        bool transferred = false;
        for (const label nb : nBytes)
        {
            transferred = transferred || nb;
        }
        if (!returnReduce(transferred, orOp<bool>()))
        {
            break;
        }

        // Arrivals carry on with what is left of their displacements
        for (const label proci : neighbourProcs)
        {
            if (nBytes[proci])
            {
                UIPstream is(proci, pBufs);
                const labelList patches(is);
                const List<vector> rest(is);
                IDLList<parcelType> arrived
                (
                    is,
                    typename parcelType::iNew(mesh)
                );

                label k = 0;
                for (parcelType& p : arrived)
                {
                    p.correctAfterParallelTransfer
                    (
                        procPatches[patches[k]],
                        trackingData()
                    );
                    parcelType* pPtr = arrived.remove(&p);
                    cloud_.addParticle(pPtr);
                    add(*pPtr, rest[k]);
                    ++k;
                }
            }
        }
    }

    return returnReduce(stopped, sumOp<label>());
}


// ************************************************************************* //
