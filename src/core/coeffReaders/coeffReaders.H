/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Namespace
    Foam::coeffReaders

Description
    Reading of model coefficients that checks every value against its
    allowed range and stops with a FatalIOError naming the keyword, the
    value found and the range. Nothing is clamped. Keywords are looked up
    literally, in the dictionary given (no patterns, no parent
    dictionaries).

Usage
    \verbatim
    using namespace coeffReaders;
    checkKeys(dict, {"A", "nu", "Dc"});
    const scalar A = getScalar(dict, "A", atLeast(0));
    const scalar nu = getScalar(dict, "nu", open(-1, 0.5));
    const scalar Dc = getScalarOrDefault(dict, "Dc", 2e-10, above(0));
    \endverbatim

SourceFiles
    coeffReaders.C

See also
    doc/dictionary.md (the errors)

\*---------------------------------------------------------------------------*/

#ifndef coeffReaders_H
#define coeffReaders_H

#include "dictionary.H"
#include "wordList.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace coeffReaders
{

//- An interval of allowed values; open or closed at either end, and
//  optionally 0 beside it (a coefficient that is off at 0)
struct range
{
    scalar lower;
    bool lowerIncluded;
    scalar upper;
    bool upperIncluded;
    bool zeroIncluded;

    bool contains(const scalar x) const;

    //- As a mathematician writes it: [0, 1], (0, inf), (-1, 0.5),
    //  0 or [1e-25, 1e-16]
    string str() const;
};

//- [lo, hi]
range closed(const scalar lo, const scalar hi);

//- [lo, inf)
range atLeast(const scalar lo);

//- (lo, inf)
range above(const scalar lo);

//- (lo, hi)
range open(const scalar lo, const scalar hi);

//- 0 or [lo, hi]
range zeroOr(const scalar lo, const scalar hi);

//- Required scalar keyword within the range
scalar getScalar(const dictionary& dict, const word& key, const range& r);

//- Optional scalar keyword (default where the paper fixes the value)
scalar getScalarOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const range& r
);

//- Optional whole-number keyword within the range (a fraction stops)
label getCountOrDefault
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const range& r
);

//- Required on/off keyword (on/off, yes/no, true/false)
bool getSwitch(const dictionary& dict, const word& key);

//- getSwitch, or def where dict has no key
bool getSwitchOrDefault
(
    const dictionary& dict,
    const word& key,
    const bool def
);

//- Stop where key holds a dictionary and a single value belongs (OpenFOAM's
//  reader would abort with a stack trace)
void checkPrimitive(const dictionary& dict, const word& key);

//- Stop on a keyword of dict that is not one of allowed (a misspelt
//  optional keyword would otherwise fall back to its default unseen)
void checkKeys(const dictionary& dict, const wordList& allowed);

//- Required keyword whose word is one of the choices' names
template<class EnumType>
EnumType getChoice
(
    const dictionary& dict,
    const word& key,
    const Enum<EnumType>& choices
)
{
    checkPrimitive(dict, key);
    const word str(dict.get<word>(key, keyType::LITERAL));

    if (!choices.found(str))
    {
        FatalIOErrorInFunction(dict)
            << "Bad value of keyword '" << key << "' in dictionary "
            << dict.name() << ": " << key << " = " << str
            << " is not one of " << choices.toc() << nl
            << exit(FatalIOError);
    }
    return choices[str];
}

//- Optional keyword whose word is one of the choices' names
template<class EnumType>
EnumType getChoiceOrDefault
(
    const dictionary& dict,
    const word& key,
    const Enum<EnumType>& choices,
    const EnumType deflt
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    return getChoice(dict, key, choices);
}

} // End namespace coeffReaders
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
