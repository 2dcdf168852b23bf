/*---------------------------------------------------------------------------*\
    meltPoolModels: physics models of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Class
    Foam::heatSourceModels::surfaceGaussian

Description
    Gaussian beam absorbed where it meets the metal surface: the weight is
        exp(-2 r^2 / w^2) * dW/dalpha max(0, grad(alpha) . d)
    (interfaceWeight::facingWeight, the weight of the surface forces and
    losses) with r the distance from the beam axis, w the 1/e^2 radius and d the
    beam direction, so that on a flat surface the absorbed flux is the
    Gaussian 2 A P / (pi w^2) exp(-2 r^2 / w^2) and on any surface the
    power goes where the beam meets it head on (grad(alpha).d is the
    projected area per volume). The factor dW/dalpha (2 rho/(rho_m +
    rho_g)) puts the power where the mass is: without it, half of it would
    go into gas cells, whose heat capacity is a thousandth of the metal's. Every surface facing the beam within its
    footprint receives power: there is no shadowing (a ray-tracing model
    would add it). Radius and direction: gaussianBeam.

\*---------------------------------------------------------------------------*/

#ifndef surfaceGaussian_H
#define surfaceGaussian_H

#include "gaussianBeam.H"

namespace Foam
{
namespace heatSourceModels
{

class surfaceGaussian
:
    public gaussianBeam
{
protected:

    tmp<scalarField> surfaceShare(const interfaceWeight& surface) const override;

public:

    TypeName("surfaceGaussian");

    surfaceGaussian(const word& type, const dictionary& dict, const fvMesh& mesh);
};

} // End namespace heatSourceModels
} // End namespace Foam

#endif
