"""The channel of the paper (tutorials/channelAgglomeration): its options,
defaults and derived values, and the benchmark's channel.

The one place where the tutorial's parameters are set. ./Allrun passes its
options to the tutorial's py, whose main() this is; it checks
them, derives the rest and writes

    flow/system/caseParameters        the channel, the fluid, the flow run
    particles/system/caseParameters   the same, plus particles and cloud run
    coupled/system/caseParameters     the same for the two-way coupled run

The cases' dictionaries ``#include "<system>/caseParameters"`` and take
their values from it ($H, $Ubar, $dParticle, ...): nothing else needs
editing. The defaults are the paper's scene (Kosinski & Hoffmann 2010,
Section 7, Figs. 5-7): 20000 quartz particles of 10 um in a 2-D channel,
L = 4 H, 128 x 32 cells, Re = 1000. The paper gives neither H nor the fluid:
here air at 20 C (nu = 1.5e-5 m2/s, rhoInf = 1.2 kg/m3) and H = 3 mm, so
U_mean = Re nu/H = 5 m/s (README.md says why).

    python3 py -help
    python3 py -particles 50 -endTime 0.0005
    python3 py -restoreDefaults   # the files as in git

Options are written OpenFOAM-style, with one dash.

channel_case() builds the benchmark's channel from the same parameters:
any number of particles at the tutorial's number density, in the analytic
Poiseuille flow.
"""

import argparse
import math
import os
import shutil
import sys

import numpy as np

from ..foamfile import FOOTER, header, number, replace_one
from ..materials import A, D, E, FRICTION, NU, RESTITUTION, RHO
from ..paths import tutorial
from ..run import run_application
from .models import E_SOFT, soft_block, with_contact_counter

# The tutorial the channel starts from (in the checkout: paths.tutorial)
TUTORIAL = "channelAgglomeration"

# Mesh of the paper: 128 x 32 square cells, L = 4 H, one cell thick in z.
N_CELLS_X = 128
N_CELLS_Y = 32
ASPECT = 4.0


def _positive(text):
    value = float(text)
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError("must be a positive number, got %s" % text)
    return value


def _nonnegative(text):
    value = float(text)
    if not (math.isfinite(value) and value >= 0):
        raise argparse.ArgumentTypeError("must be a number >= 0, got %s" % text)
    return value


def _count(text):
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError("must be an integer >= 1, got %s" % text)
    return value


def _seed(text):
    value = int(text)
    if value < 0:
        raise argparse.ArgumentTypeError("must be an integer >= 0, got %s" % text)
    return value


def parser():
    """The options of ./Allrun and their defaults (the paper's scene)."""
    p = argparse.ArgumentParser(
        prog="Allrun",
        description="The paper's channel (Kosinski & Hoffmann 2010, Figs. 5-7): "
        "develop the laminar flow (flow/), then let the particles collide and "
        "agglomerate in it, frozen (particles/), and draw Fig. 7 "
        "(collisions.png) and Fig. 6 (particles.png); with -coupled the flow "
        "and the particles together (coupled/, collisionsCoupled.png and "
        "particlesCoupled.png). Defaults are the "
        "paper's scene; H and the fluid, which the paper does not give, are "
        "air at 20 C in a 3 mm channel (see README.md).",
        formatter_class=_Formatter,
        allow_abbrev=False,
        add_help=False,
    )
    p.add_argument("-h", "-help", "--help", action="help",
                   help="show this help and exit")
    def opt(group, name, **kw):
        group.add_argument("-" + name, dest=name, **kw)

    g = p.add_argument_group("channel and fluid (stage a: flow/)")
    opt(g, "H", type=_positive, default=0.003, metavar="M",
        help="channel height [m]; length 4 H, 128 x 32 cells")
    opt(g, "Re", type=_positive, default=1000.0,
        help="Reynolds number U_mean H/nu, at most 7000 (laminar)")
    opt(g, "nu", type=_positive, default=1.5e-5, metavar="M2S",
        help="fluid kinematic viscosity [m2/s]")
    opt(g, "rhoInf", type=_positive, default=1.2, metavar="KGM3",
        help="fluid density [kg/m3] (the particles' drag; the flow does not need it)")
    opt(g, "depth", type=_positive, default=None, metavar="M",
        help="thickness dz of the one-cell-thick 2-D mesh [m] (default H/32, "
        "square cells); only a coupled run feels it: the particles' mass and "
        "volume are spread over it")
    opt(g, "flowEndTime", type=_positive, default=None, metavar="S",
        help="flow development time [s] (default 0.3 H^2/nu)")
    opt(g, "flowDeltaT", type=_positive, default=None, metavar="S",
        help="flow time step [s] (default: centreline Courant number 3.6)")

    g = p.add_argument_group("particles (stage b: particles/)")
    opt(g, "particles", type=_count, default=20000, metavar="N",
        help="number of particles, one per parcel")
    opt(g, "seed", type=_seed, default=1, help="seed of the random positions")
    opt(g, "d", type=_positive, default=D, metavar="M",
        help="primary particle diameter [m]")
    opt(g, "rho", type=_positive, default=RHO, metavar="KGM3",
        help="particle density [kg/m3]")
    opt(g, "E", type=_positive, default=E, metavar="PA",
        help="particles' Young's modulus [Pa]")
    opt(g, "poisson", type=float, default=NU, metavar="NU",
        help="particles' Poisson ratio [-]")
    opt(g, "A", type=_nonnegative, default=A, metavar="J",
        help="Hamaker constant [J]")
    opt(g, "e", type=_nonnegative, default=RESTITUTION, help="normal restitution [-]")
    opt(g, "f", type=_nonnegative, default=FRICTION, help="friction coefficient [-]")
    opt(g, "tangentialCriterion", choices=("paper", "none"), default="paper",
        help="paper: Eqs. 20 and 21; none: Eq. 20 alone")
    opt(g, "cohesion", choices=("hamakerContact", "hertzDMT", "none"),
        default="hamakerContact",
        help="cohesion law (hertzDMT: the resolved Hertz-DMT contact's outcome; "
        "none: the classic hard-sphere model)")
    opt(g, "agglomeration", choices=("on", "off"), default="on",
        help="off: every collision bounces")
    opt(g, "velocity", choices=("zero", "fluid"), default="zero",
        help="initial particle velocity: at rest or the fluid's")
    opt(g, "minGap", type=_nonnegative, default=0.0, metavar="M",
        help="least surface gap between injected particles and to walls [m]")

    g = p.add_argument_group("walls (stage b); the wall defaults are 10 um quartz on steel")
    opt(g, "walls", choices=("elastic", "adhesive"), default="elastic",
        help="elastic: the paper's smooth elastic walls (restitution 1, no "
        "friction, no adhesion); adhesive: the wall law with the values below, "
        "the pair's cohesion law, and deposition.png (scripts/plotDeposition.py)")
    opt(g, "wallA", type=_nonnegative, default=1.7e-19, metavar="J",
        help="particle-wall Hamaker constant [J]: sqrt(A_quartz A_steel), "
        "1e-19 J and 3e-19 J")
    opt(g, "wallE", type=_positive, default=2e11, metavar="PA",
        help="the wall's Young's modulus [Pa] (steel)")
    opt(g, "wallPoisson", type=float, default=0.3, metavar="NU",
        help="the wall's Poisson ratio [-] (steel)")
    opt(g, "wallRestitution", type=_nonnegative, default=0.9, metavar="E",
        help="particle-wall normal restitution [-]")
    opt(g, "wallFriction", type=_nonnegative, default=0.15, metavar="F",
        help="particle-wall friction coefficient [-]")
    opt(g, "deposition", choices=("on", "off"), default="on",
        help="on: a particle the wall captures is fixed there, a deposit; "
        "off: it is counted and stays in flight")

    g = p.add_argument_group("particle run")
    opt(g, "endTime", type=_positive, default=0.005, metavar="S", help="end time [s]")
    opt(g, "deltaT", type=_positive, default=None, metavar="S",
        help="time step [s] (default: 0.29 cells per step at the centreline)")
    opt(g, "writeInterval", type=_positive, default=None, metavar="S",
        help="write interval [s] (default endTime/5)")
    opt(g, "maxCo", type=_positive, default=0.3,
        help="cloud tracking: largest fraction of a cell per sub-step")
    opt(g, "np", type=_count, default=1, metavar="N",
        help="processors: N > 1 decomposes the particle run in N slabs along "
        "the channel (decomposePar, mpirun, reconstructPar)")
    g.add_argument("-coupled", action="store_true",
                   help="two-way coupled: DPMFoam solves the flow with the "
                   "particles' drag and volume fraction in it, from the "
                   "developed flow, held at U_mean (coupled/); without it the "
                   "particles move in the frozen flow (particles/, "
                   "icoUncoupledKinematicParcelFoam)")

    g = p.add_argument_group("this script only")
    g.add_argument("-restoreDefaults", action="store_true",
                   help="write the default caseParameters (as in git); other "
                   "options are ignored")
    g.add_argument("-quiet", action="store_true", help="print nothing")
    return p


def derive(a):
    """All values of the cases, from the parsed options ``a``."""
    H = a.H
    L = ASPECT * H
    dx = H / N_CELLS_Y
    Umean = a.Re * a.nu / H
    Umax = 1.5 * Umean
    flowEndTime = a.flowEndTime if a.flowEndTime else 0.3 * H * H / a.nu
    flowDeltaT = a.flowDeltaT if a.flowDeltaT else 3.6 * dx / Umax
    # A whole number of steps, and two writes: half-way and at the end.
    nflow = max(2, int(math.ceil(flowEndTime / flowDeltaT - 1e-9)))
    nflow += nflow % 2
    flowDeltaT = flowEndTime / nflow
    writeInterval = a.writeInterval if a.writeInterval else a.endTime / 5
    # The cloud's step: 0.29 cells at the centreline, a whole number per write
    deltaT = a.deltaT if a.deltaT else 0.29 * dx / Umax
    deltaT = writeInterval / max(1, round(writeInterval / deltaT))
    mu = a.nu * a.rhoInf
    tau = a.rho * a.d ** 2 / (18 * mu)
    # The mesh is one cell (dz) thick: a coupled run puts the particles'
    # mass and volume in that depth
    dz = a.depth if a.depth else dx
    particleMass = a.particles * a.rho * math.pi * a.d ** 3 / 6
    channelVolume = L * H * dz
    return {
        "H": H, "L": L, "minusL": -L, "dz": dz,
        "nCellsX": N_CELLS_X, "nCellsY": N_CELLS_Y,
        "fluidNu": a.nu, "fluidRhoInf": a.rhoInf, "Re": a.Re,
        "Umean": Umean, "Umax": Umax,
        "flowEndTime": flowEndTime, "flowDeltaT": flowDeltaT,
        "flowWriteInterval": flowEndTime / 2, "flowSteps": nflow,
        "flowCo": Umax * flowDeltaT / dx,
        "nParticles": a.particles, "seed": a.seed,
        "dParticle": a.d, "rhoParticle": a.rho,
        "youngsModulus": a.E, "poissonsRatio": a.poisson, "hamakerA": a.A,
        "restitution": a.e, "friction": a.f,
        "tangentialCriterion": a.tangentialCriterion, "cohesion": a.cohesion,
        "agglomeration": a.agglomeration,
        "injectionVelocity": a.velocity, "minGap": a.minGap,
        "wallType": a.walls, "wallA": a.wallA, "wallE": a.wallE,
        "wallPoisson": a.wallPoisson, "wallRestitution": a.wallRestitution,
        "wallFriction": a.wallFriction, "deposition": a.deposition,
        "cloudEndTime": a.endTime, "cloudDeltaT": deltaT,
        "cloudWriteInterval": writeInterval, "cloudMaxCo": a.maxCo,
        "nProcs": a.np,
        "coupling": "twoWay" if a.coupled else "oneWay",
        "cellsPerStep": Umax * deltaT / dx,
        "tauP": tau,
        "Rep0": Umax * a.d / a.nu,
        "areaFraction": a.particles * math.pi * a.d ** 2 / 4 / (L * H),
        "volumeFraction": particleMass / a.rho / channelVolume,
        "massLoading": particleMass / (a.rhoInf * channelVolume),
        "cellLoading": a.rho * math.pi * a.d ** 3 / 6 / (a.rhoInf * dx * dx * dz),
    }


def check(v):
    """Refuse values the cases cannot run; return warnings."""
    errors, warnings = [], []
    if v["Re"] > 7000:
        errors.append("Re = %g is above 7000: too close to the linear stability "
                      "limit of plane Poiseuille flow (Re = U_mean H/nu = 7696)"
                      % v["Re"])
    if not -1 < v["poissonsRatio"] < 0.5:
        errors.append("Poisson ratio %g is outside (-1, 0.5)" % v["poissonsRatio"])
    if v["restitution"] > 1:
        errors.append("restitution e = %g is above 1" % v["restitution"])
    if v["cohesion"] == "hertzDMT" and v["restitution"] == 0:
        errors.append("cohesion hertzDMT needs e > 0: no finite damping gives e = 0")
    if v["wallType"] == "adhesive":
        if not -1 < v["wallPoisson"] < 0.5:
            errors.append("wall Poisson ratio %g is outside (-1, 0.5)" % v["wallPoisson"])
        if v["wallRestitution"] > 1:
            errors.append("wall restitution %g is above 1" % v["wallRestitution"])
        if v["cohesion"] == "hertzDMT" and v["wallRestitution"] == 0:
            errors.append("cohesion hertzDMT needs a wall restitution > 0")
    if v["dParticle"] + 2 * v["minGap"] >= v["H"] / 2:
        errors.append("particles of d = %g m do not fit the channel of H = %g m"
                      % (v["dParticle"], v["H"]))
    if v["areaFraction"] > 0.4:
        errors.append("%d particles of d = %g m cover %.0f%% of the channel: random "
                      "sequential placement jams near 55%%; use fewer"
                      % (v["nParticles"], v["dParticle"], 100 * v["areaFraction"]))
    if v["cloudWriteInterval"] > v["cloudEndTime"] * (1 + 1e-12):
        errors.append("writeInterval %g s is longer than endTime %g s: nothing "
                      "would be written" % (v["cloudWriteInterval"], v["cloudEndTime"]))
    if v["nProcs"] > N_CELLS_X // 2:
        errors.append("np = %d: at most %d slabs of two cells along the channel"
                      % (v["nProcs"], N_CELLS_X // 2))
    if v["cloudDeltaT"] > v["cloudEndTime"]:
        errors.append("deltaT %g s is longer than endTime %g s"
                      % (v["cloudDeltaT"], v["cloudEndTime"]))
    if v["flowCo"] > 5:
        warnings.append("flow time step gives a centreline Courant number of %.1f; "
                        "above ~10 the flow run fails" % v["flowCo"])
    if v["cellsPerStep"] > 1:
        warnings.append("particles cross %.2f cells per step at the centreline"
                        % v["cellsPerStep"])
    if v["cloudDeltaT"] > v["tauP"] / 3:
        warnings.append("deltaT %g s does not resolve the particle relaxation "
                        "time %.3g s" % (v["cloudDeltaT"], v["tauP"]))
    return errors, warnings


class _Formatter(argparse.HelpFormatter):
    """Help with the defaults as the case files have them."""

    def _get_help_string(self, action):
        text = action.help or ""
        default = action.default
        if default not in (None, False, argparse.SUPPRESS) and action.option_strings:
            shown = number(default) if isinstance(default, (int, float)) else default
            text += " (default %s)" % shown
        return text


def _entry(name, value, comment):
    text = "%-20s%s;" % (name, value)
    return "%-36s// %s" % (text, comment) if comment else text


def parameters_text(v, command, particles):
    """The caseParameters dictionary of the flow case or the particle case."""
    lines = [
        "",
        "// Written by ../../caseSetup.py, do not edit: change the options of",
        "// ../../Allrun instead (./Allrun -help). The case's dictionaries",
        "// #include this file and take their values from it ($name).",
    ]
    if particles:
        lines += ["// %s" % command]
    lines += [
        "",
        "// The channel: L = 4 H, %d x %d square cells of H/32, one cell (dz) thick"
        % (N_CELLS_X, N_CELLS_Y),
        _entry("H", number(v["H"]), "channel height [m]"),
        _entry("L", number(v["L"]), "channel length, 4 H [m]"),
        _entry("minusL", number(v["minusL"]), "-L, a cyclic separation [m]"),
        _entry("dz", number(v["dz"]), "thickness [m], H/32 unless -depth"),
        _entry("nCellsX", number(v["nCellsX"]), ""),
        _entry("nCellsY", number(v["nCellsY"]), ""),
        "",
        "// The fluid and the flow: Re = U_mean H/nu, U_mean = Re nu/H",
        _entry("fluidNu", number(v["fluidNu"]), "kinematic viscosity [m2/s]"),
    ]
    if particles:
        lines.append(_entry("fluidRhoInf", number(v["fluidRhoInf"]), "density [kg/m3]"))
    lines += [
        _entry("Re", number(v["Re"]), "[-]"),
        _entry("Umean", number(v["Umean"]), "mean velocity [m/s]"),
        _entry("Ubar", "(%s 0 0)" % number(v["Umean"]), "meanVelocityForce [m/s]"),
        _entry("Umax", number(v["Umax"]), "Poiseuille centreline, 1.5 U_mean [m/s]"),
    ]
    if not particles:
        lines += [
            "",
            "// The flow run (pimpleFoam): %d steps, centreline Courant number %.2f"
            % (v["flowSteps"], v["flowCo"]),
            _entry("flowEndTime", number(v["flowEndTime"]), "[s]"),
            _entry("flowDeltaT", number(v["flowDeltaT"]), "[s]"),
            _entry("flowWriteInterval", number(v["flowWriteInterval"]), "[s]"),
        ]
    else:
        lines += [
            "",
            "// The particles: quartz-like spheres, one particle per parcel",
            _entry("nParticles", number(v["nParticles"]),
                   "area fraction %.3g%%" % (100 * v["areaFraction"])),
            "// Two-way coupled (../coupled) they are nParticles in the channel's",
            "// one-cell depth dz: volume fraction %.3g, mass loading (particle mass"
            % v["volumeFraction"],
            "// over the fluid's, rhoInf L H dz) %.3g; one particle's mass over its"
            % v["massLoading"],
            "// cell's fluid %.3g" % v["cellLoading"],
            _entry("seed", number(v["seed"]), "of the random positions"),
            _entry("dParticle", number(v["dParticle"]), "primary diameter [m]"),
            _entry("rhoParticle", number(v["rhoParticle"]), "[kg/m3]"),
            _entry("youngsModulus", number(v["youngsModulus"]), "[Pa]"),
            _entry("poissonsRatio", number(v["poissonsRatio"]), "[-]"),
            _entry("injectionVelocity", v["injectionVelocity"], "zero | fluid"),
            _entry("minGap", number(v["minGap"]), "least surface gap at injection [m]"),
            "",
            "// The collision model (cohesiveHardSphereCoeffs)",
            _entry("restitution", number(v["restitution"]), "e [-]"),
            _entry("friction", number(v["friction"]), "f [-]"),
            _entry("tangentialCriterion", v["tangentialCriterion"], "paper | none"),
            _entry("agglomeration", v["agglomeration"], "on | off"),
            _entry("cohesion", v["cohesion"], "hamakerContact | hertzDMT | none"),
            _entry("hamakerA", number(v["hamakerA"]), "Hamaker constant [J]"),
            "",
            "// The walls: elastic, the paper's; adhesive, the wall law (walls in",
            "// cohesiveHardSphereCoeffs, the pair's cohesion law) with these values",
            _entry("wallType", v["wallType"], "elastic | adhesive"),
            _entry("wallA", number(v["wallA"]), "particle-wall Hamaker constant [J]"),
            _entry("wallE", number(v["wallE"]), "the wall's Young's modulus [Pa]"),
            _entry("wallPoisson", number(v["wallPoisson"]), "the wall's Poisson ratio [-]"),
            _entry("wallRestitution", number(v["wallRestitution"]), "e [-]"),
            _entry("wallFriction", number(v["wallFriction"]), "f [-]"),
            _entry("deposition", v["deposition"], "on | off"),
            "",
            "// The particle run (../particles: icoUncoupledKinematicParcelFoam,",
            "// ../coupled: DPMFoam): %.3g cells per step at the centreline;"
            % v["cellsPerStep"],
            "// particle relaxation time %.3g s" % v["tauP"],
            _entry("cloudEndTime", number(v["cloudEndTime"]), "[s]"),
            _entry("cloudDeltaT", number(v["cloudDeltaT"]), "[s]"),
            _entry("cloudWriteInterval", number(v["cloudWriteInterval"]), "[s]"),
            _entry("cloudMaxCo", number(v["cloudMaxCo"]), "[-]"),
            _entry("nProcs", "%d" % v["nProcs"], "processors (system/decomposeParDict)"),
            _entry("coupling", v["coupling"], "oneWay: ../particles | twoWay: ../coupled"),
        ]
    return header("dictionary", "system", "caseParameters") + "\n".join(lines) + "\n" + FOOTER


def _write(path, text):
    with open(path, "w") as fh:
        fh.write(text)


def main(argv=None, folder=None):
    if folder is None:
        folder = tutorial(TUTORIAL)
    p = parser()
    a = p.parse_args(argv)
    args = [] if a.restoreDefaults else list(argv if argv is not None else sys.argv[1:])
    args = [x for x in args if x != "-quiet"]
    if a.restoreDefaults:
        a = p.parse_args(["-restoreDefaults"] + (["-quiet"] if a.quiet else []))
    command = "Options: " + (" ".join(args) if args else "none (the defaults)")
    v = derive(a)
    errors, warnings = check(v)
    if errors:
        for e in errors:
            print("caseSetup.py: error: %s" % e, file=sys.stderr)
        return 2
    _write(os.path.join(folder, "flow", "system", "caseParameters"),
           parameters_text(v, command, particles=False))
    for case in ("particles", "coupled"):
        _write(os.path.join(folder, case, "system", "caseParameters"),
               parameters_text(v, command, particles=True))
    if a.restoreDefaults:
        if not a.quiet:
            print("caseSetup.py: default caseParameters written")
        return 0
    if not a.quiet:
        for w in warnings:
            print("caseSetup.py: warning: %s" % w, file=sys.stderr)
        print("Channel H = %s m, L = %s m, %d x %d cells; Re = %s, nu = %s m2/s, "
              "U_mean = %s m/s"
              % (number(v["H"]), number(v["L"]), N_CELLS_X, N_CELLS_Y, number(v["Re"]),
                 number(v["fluidNu"]), number(v["Umean"])))
        print("Flow: to t = %s s (%.3g H^2/nu) in %d steps of %s s (centreline Co %.2f)"
              % (number(v["flowEndTime"]), v["flowEndTime"] * v["fluidNu"] / v["H"] ** 2,
                 v["flowSteps"], number(v["flowDeltaT"]), v["flowCo"]))
        print("Particles: %d of d = %s m, rho = %s kg/m3 (area fraction %.3g%%, "
              "relaxation time %.3g s, Re_p <= %.2f at rest in the flow)"
              % (v["nParticles"], number(v["dParticle"]), number(v["rhoParticle"]),
                 100 * v["areaFraction"], v["tauP"], v["Rep0"]))
        print("Mass loading %.3g (particle mass / (fluid density x channel volume "
              "L H dz), dz = %s m the mesh's depth; volume fraction %.3g; one "
              "particle's mass / its cell's fluid %.3g): %s"
              % (v["massLoading"], number(v["dz"]), v["volumeFraction"], v["cellLoading"],
                 "two-way coupled (DPMFoam, coupled/)" if v["coupling"] == "twoWay"
                 else "one-way, the flow frozen (particles/)"))
        print("Particle run: to t = %s s in steps of %s s (%.3g cells per step at the "
              "centreline), written every %s s"
              % (number(v["cloudEndTime"]), number(v["cloudDeltaT"]), v["cellsPerStep"],
                 number(v["cloudWriteInterval"])))
        if v["wallType"] == "adhesive":
            print("Walls: adhesive (%s, A = %s J, E = %s Pa, nu = %s, e = %s, f = %s), "
                  "deposition %s"
                  % (v["cohesion"], number(v["wallA"]), number(v["wallE"]),
                     number(v["wallPoisson"]), number(v["wallRestitution"]),
                     number(v["wallFriction"]), v["deposition"]))
        else:
            print("Walls: elastic (the paper's: restitution 1, no friction, no adhesion)")
    return 0


def channel_case(directory, n, model, cal=None, resolution=12, steps=20, delta_t=None,
                 coeffs=None, ranks=1, velocity="fluid", height=None, walls="elastic",
                 nx=None, options=()):
    """The paper's channel (tutorials/channelAgglomeration) with n particles at
    the tutorial's number density (20000 in 128 x 32 cells): a channel of
    round(128 n/20000) cells along x (density within 2% of the tutorial's),
    the analytic Poiseuille profile at the cell centres as the frozen flow
    (write_poiseuille), particles started with the fluid's velocity (so the
    soft sphere's sub-cycle count, set by the fastest particle, is steady
    from the first step). ``height``: the channel's H [m] (caseSetup's
    default if None). ``walls``: the channel's -walls (elastic: the paper's;
    adhesive: the wall law, deposition on); ``nx``: the cells along x, for
    another density; ``options``: more of the channel's options. Runs
    blockMesh."""
    nx = nx or max(4, int(round(N_CELLS_X * n / 20000)))
    common = ["-particles", str(n), "-velocity", velocity, "-walls", walls] + list(options)
    if height:
        common += ["-H", repr(height)]
    v0 = derive(parser().parse_args(common))
    dt = delta_t or v0["cloudDeltaT"]
    args = parser().parse_args(
        common + ["-deltaT", repr(dt), "-endTime", repr(steps * dt),
                  "-writeInterval", repr(steps * dt)])
    v = derive(args)
    v["nCellsX"] = nx
    v["L"] = nx * v["dz"]
    v["minusL"] = -v["L"]
    v["areaFraction"] = n * math.pi * D ** 2 / 4 / (v["L"] * v["H"])
    v["nProcs"] = ranks
    if model == "pairCollision":
        v["youngsModulus"] = E_SOFT
    if os.path.exists(directory):
        shutil.rmtree(directory)
    channel = tutorial(TUTORIAL)
    src = os.path.join(channel, "particles")
    for part in ("constant", "system"):
        shutil.copytree(os.path.join(src, part), os.path.join(directory, part),
                        ignore=shutil.ignore_patterns("polyMesh"))
    shutil.copy(os.path.join(channel, "flow", "system", "blockMeshDict"),
                os.path.join(directory, "system"))
    with open(os.path.join(directory, "system", "caseParameters"), "w") as fh:
        fh.write(parameters_text(v, "benchmark.py: %d particles, %d cells along x"
                                           % (n, nx), particles=True))
    props = os.path.join(directory, "constant", "kinematicCloudProperties")
    with open(props) as fh:
        text = fh.read()
    if model == "none":
        text = replace_one(r"(?m)^(\s*)collisionModel\s+cohesiveHardSphere;",
                           r"\1collisionModel none;", text, "collisionModel line")
    elif model == "pairCollision":
        text = with_contact_counter(text)
        text = replace_one(r"(?m)^\s*collisionModel\s+cohesiveHardSphere;\n",
                           "    " + soft_block(cal, resolution), text, "collisionModel line")
    elif coeffs is not None:
        raise ValueError("the channel takes its coefficients from caseSetup")
    with open(props, "w") as fh:
        fh.write(text)
    run_application(directory, ["blockMesh"])
    write_poiseuille(directory, nx, v["nCellsY"], v["dz"], v["Umean"])
    return {"directory": directory, "n": n, "deltaT": dt, "steps": steps, "nx": nx,
            "areaFraction": v["areaFraction"]}


def poiseuille_cells(nx, ny, dy, Umean):
    """u(y) = 6 U_mean (y/H)(1 - y/H) at the centres of blockMesh's nx x ny
    cells (x fastest), as an (nx ny,) array."""
    y = (np.arange(ny) + 0.5) / ny
    return np.tile(6 * Umean * y * (1 - y), (nx, 1)).T.reshape(-1)


def write_poiseuille(directory, nx, ny, dy, Umean):
    """0/U of the channel: the analytic profile, boundaries as ../flow's."""
    u = poiseuille_cells(nx, ny, dy, Umean)
    os.makedirs(os.path.join(directory, "0"), exist_ok=True)
    with open(os.path.join(directory, "0", "U"), "w") as fh:
        fh.write(header("volVectorField", "0", "U"))
        fh.write("dimensions      [0 1 -1 0 0 0 0];\n\ninternalField   nonuniform "
                 "List<vector>\n%d\n(\n" % len(u))
        fh.write("".join("(%r 0 0)\n" % float(x) for x in u))
        fh.write(")\n;\n\nboundaryField\n{\n    walls { type noSlip; }\n"
                 "    left { type cyclic; }\n    right { type cyclic; }\n"
                 "    frontAndBack { type empty; }\n}\n" + FOOTER)
