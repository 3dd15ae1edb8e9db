/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "initialOverlapHandling.H"
#include "initialOverlaps.H"
#include "coeffReaders.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::initialOverlapHandling::mode>
Foam::initialOverlapHandling::modeNames
({
    { mode::error, "error" },
    { mode::warn, "warn" },
    { mode::resolve, "resolve" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::initialOverlapHandling::initialOverlapHandling
(
    const dictionary& coeffs,
    const word& cloud
)
:
    mode_
    (
        coeffReaders::getChoiceOrDefault
        (
            coeffs,
            "initialOverlaps",
            modeNames,
            mode::warn
        )
    ),
    coeffsName_(coeffs.name()),
    cloud_(cloud)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::initialOverlapHandling::check
(
    stepSpheres& spheres,
    const scalar dt
) const
{
    const List<initialOverlaps::overlap> pairs
    (
        initialOverlaps::find
        (
            spheres.spheres,
            spheres.images,
            spheres.appeared,
            dt
        )
    );
    if (pairs.empty())
    {
        return 0;
    }

    const word& cloud = cloud_;
    auto describe = [&](OStringStream& os, const initialOverlaps::overlap& o)
    {
        const stepCollisions::sphere& a = spheres.spheres[o.a];
        const stepCollisions::sphere& b = spheres.spheres[o.b];
        os  << nl << "    (origProc origId) " << spheres.keys[o.a] << " at "
            << initialOverlaps::centre(a, o.t) << " and " << spheres.keys[o.b]
            << " at " << initialOverlaps::centre(b, o.t) + o.shift
            << ": overlap " << o.depth << " m, "
            << o.depth/(2*min(a.r, b.r)) << " of the smaller diameter";
    };

    // No normal to collide or separate them along, whatever the mode
    for (const initialOverlaps::overlap& o : pairs)
    {
        if (initialOverlaps::coincident(spheres.spheres, o))
        {
            OStringStream msg;
            describe(msg, o);
            FatalErrorInFunction
                << "collisionModel cohesiveHardSphere of cloud " << cloud
                << ": two particles start at one point:" << msg.str().c_str()
                << nl << "Their contact has no normal. A particle injected"
                << " twice (a table or positions file that lists it twice,"
                << " or two injection models at one place) is the usual"
                << " cause." << nl << exit(FatalError);
        }
    }

    const label nShown = min(pairs.size(), label(10));
    if (mode_ == mode::error)
    {
        OStringStream msg;
        for (label k = 0; k < nShown; ++k)
        {
            describe(msg, pairs[k]);
        }
        FatalErrorInFunction
            << "collisionModel cohesiveHardSphere of cloud " << cloud << ": "
            << pairs.size() << " pairs of particles overlap where they start"
            << " (injected in this step, or read at the start of the case)"
            << (pairs.size() > nShown ? "; the first 10:" : ":")
            << msg.str().c_str() << nl
            << "A cloud that starts overlapping is nearly always a set-up"
            << " error: a table or positions file in the wrong units or"
            << " reused, or a seeding that does not keep particles apart."
            << " To collide them as they are, set initialOverlaps warn in "
            << coeffsName_ << "; to move them apart first,"
            << " initialOverlaps resolve." << nl << exit(FatalError);
    }

    if (mode_ == mode::warn)
    {
        OStringStream msg;
        describe(msg, pairs[0]);
        Info<< "    cohesiveHardSphere: " << pairs.size() << " pairs of"
            << " particles overlap where they start (initialOverlaps warn:"
            << " collided as they are); the first:" << msg.str().c_str()
            << endl;
        return pairs.size();
    }

    // Resolve: the start of each path moved, the path's end with it (the
    // sphere's outcome moves the parcel there)
    const label n = spheres.spheres.size();
    List<vector> moved(n, Zero);
    const label passes = initialOverlaps::separate
    (
        spheres.spheres,
        spheres.images,
        spheres.appeared,
        dt,
        moved
    );
    if (passes < 0)
    {
        FatalErrorInFunction
            << "collisionModel cohesiveHardSphere of cloud " << cloud
            << ": initialOverlaps resolve could not move " << pairs.size()
            << " overlapping pairs apart in " << initialOverlaps::maxPasses
            << " passes: the particles are packed too densely to lie apart"
            << " where they start." << nl << exit(FatalError);
    }
    label nMoved = 0;
    label farthest = -1;
    for (label i = 0; i < n; ++i)
    {
        if (moved[i] != vector::zero)
        {
            ++nMoved;
            spheres.pathChanged[i] = true;
            if (farthest < 0 || mag(moved[i]) > mag(moved[farthest]))
            {
                farthest = i;
            }
        }
    }
    Info<< "    cohesiveHardSphere: " << pairs.size() << " pairs of particles"
        << " overlapped where they start (initialOverlaps resolve): "
        << nMoved << " particles moved apart along their centre lines, in "
        << passes << " passes, by at most " << mag(moved[farthest]) << " m ("
        << spheres.keys[farthest] << ')' << endl;
    label listed = 0;
    for (label i = 0; i < n && listed < nShown; ++i)
    {
        if (moved[i] != vector::zero)
        {
            Info<< "        " << spheres.keys[i] << " moved by " << moved[i]
                << " m" << endl;
            ++listed;
        }
    }
    if (nMoved > listed)
    {
        Info<< "        and " << nMoved - listed << " more" << endl;
    }
    return pairs.size();
}


// ************************************************************************* //
