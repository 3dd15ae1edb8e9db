"""Where the package finds the files it does not carry itself.

The package's own templates (templates/, package data) come with it
wherever it is installed: template(name). The tutorials are user-facing
cases of the project's checkout (tutorials/), not package data: the case
builders that start from one (cases.channel from channelAgglomeration) and
the front ends in scripts/ find them through checkout() and tutorial(name),
which work when the package is the checkout's scripts/cohesivehs (scripts/
on PYTHONPATH, as scripts/env.sh sets it, or ``pip install -e`` of the
checkout) and otherwise raise CheckoutError saying so.
"""
import os

# This package's folder (scripts/cohesivehs in the checkout)
PACKAGE = os.path.dirname(os.path.abspath(__file__))


class CheckoutError(RuntimeError):
    """The package is not run from the project's checkout, or the checkout
    lacks what was asked for."""


def template(name):
    """The package's template case ``name`` (templates/<name>)."""
    return os.path.join(PACKAGE, "templates", name)


def checkout():
    """The top folder of the project's checkout this package is part of
    (scripts/cohesivehs/../..): CheckoutError if the package is not inside
    one (an installed copy: install it with ``pip install -e <checkout>``
    or put the checkout's scripts/ on PYTHONPATH)."""
    top = os.path.dirname(os.path.dirname(PACKAGE))
    marks = (os.path.join(top, "scripts", "env.sh"), os.path.join(top, "tutorials"))
    if not (os.path.isfile(marks[0]) and os.path.isdir(marks[1])):
        raise CheckoutError(
            "cohesivehs at %s is not run from the project's checkout (no scripts/env.sh "
            "and tutorials/ in %s): the tutorials are not installed with the package; use "
            "the checkout's scripts/ (source scripts/env.sh, or pip install -e <checkout>)"
            % (PACKAGE, top))
    return top


def tutorial(name):
    """The checkout's tutorial case ``name`` (tutorials/<name>):
    CheckoutError if there is no checkout (checkout()) or no such
    tutorial in it."""
    path = os.path.join(checkout(), "tutorials", name)
    if not os.path.isdir(path):
        raise CheckoutError("no tutorial %s in the checkout (%s)" % (name, path))
    return path
