/*---------------------------------------------------------------------------*\
    meltPoolModels: physics models of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Class
    Foam::heatSourceModels::firstHitGaussian

Description
    Gaussian beam absorbed where it first meets metal: every column of
    cells along the beam is a bundle of rays that enters at the top of the
    mesh and gives up its power to the metal in the order it meets it, so
    that whatever lies in the shadow of metal higher up (the substrate
    under a particle, the lower side of a particle, a particle under
    another) receives nothing. Marching down a column (columnShadow) with the remaining
    fraction R (1 at the top), a cell of metal indicator W takes
        R W,    and    R -> R (1 - W),
    W = W(alpha) the density-weighted indicator of interfaceWeight, the
    weight of the surface forces and losses: a column has given up all its
    power at its first pure metal cell, a partly filled interface cell
    passes the rest on, and metal fog takes the share of its mass, W ~
    alpha^2 (2e-6 at alpha 1e-3). With alpha instead of W (the cell's
    cross-section covered), fog of fraction 0.01 took a hundredth of the
    column's power with a hundredth of the mass and no conduction to the
    bulk: on the quick study's layer 1 (42 W absorbed, to 1 ms) it reached
    4500 K, and the melt left fog of 53 % of the powder volume, against
    10 % with W (issue 12). The weight is that share
    over the cell length, times the Gaussian of the column's distance r
    from the beam axis,
        exp(-2 r^2 / w^2) R W / h,
    w the 1/e^2 radius, so that on a flat surface the absorbed flux is the
    Gaussian 2 A P / (pi w^2) exp(-2 r^2 / w^2) (as surfaceGaussian's);
    heatSourceModel normalises it to absorptivity times the beam power.
    Rays are not reflected: the absorptivity must stand for all the light
    that the bed keeps (see the study template's heatSourceProperties).

    The columns are grid lines: the mesh must be uniform Cartesian
    (uniformGrid: a FatalError naming this entry otherwise) and the beam
    direction along one of its axes (a FatalIOError naming `direction`
    otherwise). Decomposed, each rank marches the whole columns through
    its cells, their metal fraction gathered from the ranks that hold
    them, so a column crossing processor boundaries gives the same result
    as in serial.

        heatSource          firstHitGaussian;   // radius and direction
                                                // (a mesh axis): gaussianBeam

\*---------------------------------------------------------------------------*/

#ifndef firstHitGaussian_H
#define firstHitGaussian_H

#include "gaussianBeam.H"
#include "columnShadow.H"

namespace Foam
{
namespace heatSourceModels
{

class firstHitGaussian
:
    public gaussianBeam
{
    const uniformGrid grid_;
    const columnShadow shadow_;

protected:

    tmp<scalarField> surfaceShare(const interfaceWeight& surface) const override;

public:

    TypeName("firstHitGaussian");

    firstHitGaussian(const word& type, const dictionary& dict, const fvMesh& mesh);
};

} // End namespace heatSourceModels
} // End namespace Foam

#endif
