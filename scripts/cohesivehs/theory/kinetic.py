"""Closed forms of the kinetic theory of a 2-D gas of hard disks, against
which the cloud's collision statistics are checked.

T is the granular temperature per degree of freedom, T = m <u_x^2> (a kinetic
energy, in J), n the number of disks per unit area, sigma their diameter.
"""
import math


def henderson_chi(phi):
    """Henderson's pair correlation at contact for hard disks at area
    fraction phi: chi = (1 - 7 phi/16)/(1 - phi)^2."""
    return (1 - 7 * phi / 16) / (1 - phi) ** 2


def enskog_collision_frequency(n, sigma, T, m, phi):
    """Collisions per particle per unit time of a 2-D hard-disk gas
    (Enskog): omega = 2 sqrt(pi) chi n sigma sqrt(T/m)."""
    return 2 * math.sqrt(math.pi) * henderson_chi(phi) * n * sigma * math.sqrt(T / m)


def haff_temperature(t, T0, e, omega0):
    """Haff's cooling law of a homogeneous 2-D gas of restitution e:
    T = T0/(1 + t/tau)^2 with 1/tau = (1 - e^2) omega0/4, omega0 the
    collision frequency at T0 (each collision removes (1 - e^2) T on average
    and there are N omega/2 per unit time, so dT/dt = -(1 - e^2) omega T/2,
    omega ~ sqrt(T))."""
    tau = 4 / ((1 - e**2) * omega0)
    return T0 / (1 + t / tau) ** 2
