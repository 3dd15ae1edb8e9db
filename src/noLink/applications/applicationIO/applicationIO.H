/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Namespace
    Foam::applicationIO

Description
    What the project's applications share: a dictionary file in, given as
    the one argument, with no case, and JSON values out, one object a line:
    numbers with 17 significant digits (a double read back exactly),
    vectors as arrays, quoted words.

\*---------------------------------------------------------------------------*/

#ifndef applicationIO_H
#define applicationIO_H

#include "argList.H"
#include "IFstream.H"
#include "vector.H"

#include <iomanip>
#include <sstream>
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace applicationIO
{

//- No case, banner, job info, function objects, libraries or parallel run:
//  call before constructing the argList
inline void noCase()
{
    argList::noBanner();
    argList::noParallel();
    argList::noJobInfo();
    argList::noFunctionObjects();
    argList::noLibs();
    argList::noCheckProcessorDirectories();
}


//- The dictionary file named by the first argument
inline dictionary readDictFile(const argList& args)
{
    const fileName dictFile(args[1]);
    IFstream is(dictFile);
    if (!is.good())
    {
        FatalErrorInFunction
            << "Cannot read the dictionary file " << dictFile << nl
            << exit(FatalError);
    }
    return dictionary(is);
}


inline std::string number(const scalar x)
{
    std::ostringstream os;
    os << std::setprecision(17) << x;
    return os.str();
}


inline std::string array(const vector& v)
{
    return
        "[" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z())
      + "]";
}


inline std::string quoted(const std::string& s)
{
    return "\"" + s + "\"";
}

} // End namespace applicationIO
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
