/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::initialOverlapHandling

Description
    What collisionModel cohesiveHardSphere does with particles that overlap
    where they start (initialOverlaps, the pairs of which one is new:
    injected in the step, or read at the start of a case):
    - error: the pairs are listed, by (origProc origId), position and
      overlap, and the run stops;
    - warn (the default): they are counted in the log and collided as they
      are;
    - resolve: each pair is moved apart along its centre line to contact,
      its centre of mass kept, and how far each particle moved is said in
      the log.
    Coincident centres stop the run in every mode: their contact has no
    normal.

Usage
    In cohesiveHardSphereCoeffs:
    \verbatim
    initialOverlaps     warn;       // error | warn | resolve
    \endverbatim

SourceFiles
    initialOverlapHandling.C

See also
    Foam::initialOverlaps
    Foam::CohesiveHardSphere

\*---------------------------------------------------------------------------*/

#ifndef initialOverlapHandling_H
#define initialOverlapHandling_H

#include "stepSpheres.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class initialOverlapHandling Declaration
\*---------------------------------------------------------------------------*/

class initialOverlapHandling
{
public:

    // Public data types

        enum class mode
        {
            error,
            warn,
            resolve
        };

        static const Enum<mode> modeNames;


private:

    // Private data

        //- The mode, and where it was read (for the error's advice)
        const mode mode_;
        const fileName coeffsName_;

        //- The cloud's name
        const word cloud_;


public:

    // Constructors

        //- Construct from the model's coefficients (initialOverlaps)
        initialOverlapHandling(const dictionary& coeffs, const word& cloud);


    // Member Functions

        //- The pairs of the step's spheres of which one is new that overlap
        //  where they start: stopped, said or separated (then their paths'
        //  starts moved, and marked as changed); their number
        label check(stepSpheres& spheres, const scalar dt) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
