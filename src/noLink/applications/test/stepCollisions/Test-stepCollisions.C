/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    Test-stepCollisions

Description
    Runs one step of the hard-sphere scheduler (stepCollisions, with its
    sweptBoxGrid) on a scene of spheres, periodic images and wall faces,
    without a mesh or a cloud, and writes what it did as JSON objects, one
    per line, to standard output: every collision in time order, the state
    of every sphere at the end of the step, the counts and, with
    -candidates, the pairs the broad phase offered at the start.

    Input, an OpenFOAM dictionary file (SI units):
    \verbatim
    deltaT  1e-4;
    cohesiveHardSphereCoeffs { e 0.9; f 0.15; ... }   // as in a cloud, with
                                                      // maxCollisionsPerStep
    spheres
    (
        // at the start of the step; rho or m; key optional, (0 index)
        { d 1e-5; rho 2200; x (0 0 0); U (0.1 0 0); omega (0 0 0); key (0 0); }
    );
    images                          // optional: sphere index seen at x + shift
    (
        { index 0; shift (1e-3 0 0); }
    );
    walls                           // optional: faces, every sphere sees all
    (
        {
            centre (5e-4 0 0);
            normal (0 -1 0);        // out of the domain
            points ((0 0 -1) (0 0 1) (1e-3 0 1) (1e-3 0 -1));  // anticlockwise
        }                                                     // about normal
    );
    \endverbatim

    Output, one object a line (the law's log lines never start with '{'):
    \verbatim
    {"event": "pair", "time": t, "a": a, "b": b, "outcome": "bounce"}
    {"event": "pair", ..., "outcome": "agglomerate", "agglomerate": k}
    {"event": "wall", "time": t, "a": a, "wall": w, "outcome": "bounce"}
    {"sphere": i, "alive": true, "key": [p, q], "d": .., "m": ..,
     "x": [..], "U": [..], "omega": [..]}                   // on one line
    {"candidate": [a, b], "shift": [..]}
    {"counts": {"collisions": .., "bounces": .., ...}}
    \endverbatim
    Spheres are numbered as stepCollisions numbers them: the given ones,
    then the agglomerates in the order they form; x is in the sphere's
    frame (an agglomerate's is its first parent's).

\*---------------------------------------------------------------------------*/

#include "stepCollisions.H"
#include "coeffReaders.H"
#include "mathematicalConstants.H"
#include "applicationIO.H"

#include <iostream>

using namespace Foam;
using namespace Foam::applicationIO;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Every sphere may touch every wall face
class allWalls
:
    public stepCollisions::wallSource
{
    List<stepCollisions::wallFace> walls_;

    labelList all_;

    List<stepCollisions::wallPlane> planes_;

    mutable labelList near_;

public:

    explicit allWalls(const List<stepCollisions::wallFace>& walls)
    :
        walls_(walls),
        all_(identity(walls.size())),
        planes_(stepWalls::groupWalls(walls, all_)),
        near_()
    {}

    virtual const labelUList& wallFaces(const label) const
    {
        return all_;
    }

    virtual const UList<stepCollisions::wallPlane>& wallPlanes
    (
        const label
    ) const
    {
        return planes_;
    }

    virtual const labelUList& nearWalls(const label n) const
    {
        near_ = walls_.size() ? identity(n) : labelList();
        return near_;
    }

    virtual const List<stepCollisions::wallFace>& walls() const
    {
        return walls_;
    }
};


//- Entry i of the list called listName, named so in error messages
dictionary listEntry
(
    const dictionary& dict,
    const List<dictionary>& list,
    const word& listName,
    const label i
)
{
    dictionary entryDict(list[i]);
    entryDict.name() = dict.name() + "/" + listName + "/" + Foam::name(i);
    return entryDict;
}


stepCollisions::sphere readSphere(const dictionary& dict)
{
    const coeffReaders::range positive(coeffReaders::above(0));

    stepCollisions::sphere s;
    const scalar d = coeffReaders::getScalar(dict, "d", positive);
    s.r = d/2;
    s.m =
        dict.found("m", keyType::LITERAL)
      ? coeffReaders::getScalar(dict, "m", positive)
      : coeffReaders::getScalar(dict, "rho", positive)
       *constant::mathematical::pi*pow3(d)/6;
    s.x = dict.get<vector>("x", keyType::LITERAL);
    s.U = dict.get<vector>("U", keyType::LITERAL);
    s.omega = dict.get<vector>("omega", keyType::LITERAL);
    return s;
}


stepCollisions::wallFace readWall(const dictionary& dict)
{
    stepCollisions::wallFace w;
    w.centre = dict.get<point>("centre", keyType::LITERAL);
    w.normal = dict.get<vector>("normal", keyType::LITERAL);
    w.points = dict.get<pointField>("points", keyType::LITERAL);

    if (!(mag(w.normal) > 0) || w.points.size() < 3)
    {
        FatalIOErrorInFunction(dict)
            << "a wall face needs a non-zero normal and at least 3 points:"
            << " normal = " << w.normal << ", " << w.points.size()
            << " points" << nl
            << exit(FatalIOError);
    }
    w.normal /= mag(w.normal);
    // The paper's smooth elastic wall
    w.law = -1;
    w.patch = -1;
    return w;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Run one step of the hard-sphere scheduler (stepCollisions) on the"
        " spheres, periodic images and wall faces of a dictionary file and"
        " write every collision in order, every sphere's final state and the"
        " counts as JSON objects, one per line."
    );
    argList::addArgument("dictFile", "The scene: deltaT, law, spheres, walls");
    argList::addBoolOption
    (
        "candidates",
        "Also write the pairs the broad phase offered at the start"
    );
    applicationIO::noCase();

    argList args(argc, argv);
    const dictionary dict(applicationIO::readDictFile(args));

    const scalar deltaT =
        coeffReaders::getScalar(dict, "deltaT", coeffReaders::above(0));

    const dictionary& coeffs = dict.subDict("cohesiveHardSphereCoeffs");
    const cohesiveHardSphereLaw law(coeffs);

    const List<dictionary> sphereDicts(dict.lookup("spheres"));
    DynamicList<stepCollisions::sphere> spheres(sphereDicts.size());
    DynamicList<labelPair> keys(sphereDicts.size());
    forAll(sphereDicts, i)
    {
        const dictionary sphereDict(listEntry(dict, sphereDicts, "spheres", i));
        spheres.append(readSphere(sphereDict));
        keys.append
        (
            sphereDict.getOrDefault<labelPair>("key", labelPair(0, i))
        );
    }

    const List<dictionary> imageDicts
    (
        dict.getOrDefault<List<dictionary>>("images", List<dictionary>())
    );
    List<stepCollisions::image> images(imageDicts.size());
    forAll(imageDicts, i)
    {
        const dictionary imageDict(listEntry(dict, imageDicts, "images", i));
        images[i].index = imageDict.get<label>("index", keyType::LITERAL);
        images[i].shift = imageDict.get<vector>("shift", keyType::LITERAL);
        if (images[i].index < 0 || images[i].index >= spheres.size())
        {
            FatalIOErrorInFunction(imageDict)
                << "index = " << images[i].index << " is not a sphere's"
                << " (0 to " << spheres.size() - 1 << ")" << nl
                << exit(FatalIOError);
        }
    }

    const List<dictionary> wallDicts
    (
        dict.getOrDefault<List<dictionary>>("walls", List<dictionary>())
    );
    List<stepCollisions::wallFace> walls(wallDicts.size());
    forAll(wallDicts, i)
    {
        walls[i] = readWall(listEntry(dict, wallDicts, "walls", i));
    }

    const label nGiven = spheres.size();
    const allWalls source(walls);
    const PtrList<cohesiveHardSphereWallLaw> noWallLaws;
    stepCollisions step
    (
        law, source, noWallLaws, 0, stepCollisions::maxCollisionsPerStep(coeffs)
    );
    stepCollisions::stepLog log;
    step.logTo(&log);
    step.run(deltaT, 0, spheres, keys, images);

    label agglomerate = nGiven;
    for (const stepCollisions::eventRecord& ev : log.events)
    {
        std::cout
            << "{\"event\": " << quoted(ev.b < 0 ? "wall" : "pair")
            << ", \"time\": " << number(ev.time)
            << ", \"a\": " << ev.a;
        if (ev.b < 0)
        {
            std::cout << ", \"wall\": " << ev.wall;
        }
        else
        {
            std::cout << ", \"b\": " << ev.b;
        }
        std::cout
            << ", \"outcome\": "
            << quoted(ev.agglomerated ? "agglomerate" : "bounce");
        if (ev.agglomerated)
        {
            std::cout << ", \"agglomerate\": " << agglomerate++;
        }
        std::cout << "}\n";
    }

    for (label i = 0; i < step.size(); ++i)
    {
        const stepCollisions::sphere s(step.final(i));
        std::cout
            << "{\"sphere\": " << i
            << ", \"alive\": " << (step.alive(i) ? "true" : "false")
            << ", \"key\": [" << step.key(i).first() << ", "
            << step.key(i).second() << "]"
            << ", \"d\": " << number(2*s.r)
            << ", \"m\": " << number(s.m)
            << ", \"x\": " << array(s.x)
            << ", \"U\": " << array(s.U)
            << ", \"omega\": " << array(s.omega) << "}\n";
    }

    if (args.found("candidates"))
    {
        for (const stepCollisions::candidate& c : log.candidates)
        {
            std::cout
                << "{\"candidate\": [" << c.a << ", " << c.b << "]"
                << ", \"shift\": " << array(c.shift) << "}\n";
        }
    }

    const stepCollisions::counts& n = step.stepCounts();
    std::cout
        << "{\"counts\": {\"collisions\": " << n.collisions
        << ", \"bounces\": " << n.bounces
        << ", \"agglomerations\": " << n.agglomerations
        << ", \"repeats\": " << n.repeats
        << ", \"wallCollisions\": " << n.wallCollisions
        << ", \"overlapping\": " << n.overlapping
        << ", \"capped\": " << n.capped << "}}" << std::endl;

    return 0;
}


// ************************************************************************* //
