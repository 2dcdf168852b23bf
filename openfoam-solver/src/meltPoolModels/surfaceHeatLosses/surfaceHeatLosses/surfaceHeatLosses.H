/*---------------------------------------------------------------------------*\
    meltPoolModels: physics models of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Class
    Foam::surfaceHeatLosses

Description
    The heat losses of the metal surface (the models of the `heatLosses`
    sub-dictionary of constant/surfaceProperties, none without it) as a
    sink of the temperature equation, per volume on the diffuse interface:

        S = sum over the losses of q_i(T) |grad W|

    |grad W| (interfaceWeight, the weight of the surface forces and the
    laser) integrates to 1 across the interface, so the sink per area is q;
    it lies on the metal side, as the laser's power does, because the gas has a two-thousandth of the metal's
    heat capacity and a loss taken from gas cells would cool them to
    absurd temperatures. Each q_i is linearised about the current T
    (q_i(T*) + dq_i/dT (T - T*), the slope implicit), which keeps
    evaporation, exponential in T, stable at any time step.

    With the entry `visibleFrom` (a mesh axis, e.g. (0 0 1): the
    surroundings are above), a surface loses heat only where it sees the
    surroundings along that direction: the weight is multiplied by the
    fraction of a column that reaches the cell from there past the metal
    (columnShadow), leaving out the cell next to it, which is the surface's
    own interface layer. The top surface of a bed loses heat; the pores
    under particles, the substrate under them and the lower sides of
    particles do not, as they see only other metal. Needs a uniform
    Cartesian mesh (cartesianGrid); without the entry every surface loses heat.

    The power of each loss in the solved step is published as a
    uniformDimensionedScalarField "surfaceHeatLoss:<name>" [W] for the
    energyBalance function object; the total loss per volume is written
    as surfaceHeatLoss [W/m^3].

\*---------------------------------------------------------------------------*/

#ifndef surfaceHeatLosses_H
#define surfaceHeatLosses_H

#include "surfaceHeatLossModel.H"
#include "interfaceWeight.H"
#include "columnShadow.H"
#include "fvMatrices.H"
#include "uniformDimensionedFields.H"
#include "PtrList.H"

namespace Foam
{

class surfaceHeatLosses
{
    const interfaceWeight& weight_;
    // With `visibleFrom`: the losses only where the surface sees the
    // surroundings along it.
    autoPtr<cartesianGrid> grid_;
    autoPtr<columnShadow> view_;
    PtrList<surfaceHeatLossModel> models_;
    PtrList<uniformDimensionedScalarField> powers_;

    // The interface weight of every cell, times what it sees of the
    // surroundings with visibleFrom (correct()).
    scalarField surfaceWeight_;

    // The linearisation of the last sink(): per loss, w q(T*) [W/m^3] and
    // w dq/dT(T*) [W/(m^3 K)], w the interface weight; and T*.
    List<scalarField> rates_;
    List<scalarField> slopes_;
    scalarField linearisationTemperature_;

    volScalarField loss_;

public:

    // The prefix of the published powers' names.
    static const word powerPrefix;

    surfaceHeatLosses
    (
        const dictionary& surfaceProperties,
        const dictionary& metalDict,
        const interfaceWeight& weight
    );

    // The weight of every cell from the current metal fraction: once a
    // step, before the temperature equation's liquid-fraction iterations.
    void correct();

    // The losses [W], linearised about the current T, for the right-hand
    // side of the temperature equation (subtract it).
    tmp<fvScalarMatrix> sink(const volScalarField& T);

    // The power of each loss with the linearisation of the last sink() at
    // the solved T, published for energyBalance.
    void correctPowers(const volScalarField& T);
};

} // End namespace Foam

#endif
