/*---------------------------------------------------------------------------*\
    meltPoolModels: physics models of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Class
    Foam::residueGathering

Description
    A conservative clean-up of the sub-cell metal the keyhole leaves in the
    gas (the residue: metal in cells below one half with no face neighbour
    above one half). Every step each residue cell within `reach` face steps
    of a metal cell (one above one half: the melt's surface or a resolved
    drop) passes its metal to its face neighbours one step nearer that
    metal, in equal shares, limited so that no receiver exceeds a fraction
    of one. The residue so returns to the nearest resolved metal at one
    cell a step, and none is gathered into new drops. The move is a metal
    volume flux across the faces, added to the alpha equation's flux
    (alphaPhi10) and to the mass flux (rhoPhi), so that the metal volume
    and the mass and momentum the momentum equation sees are conserved to
    round-off, and the temperature equation advects the metal's enthalpy
    with the same flux. That conserves energy only to the consistency of
    its variable heat capacities: the verification case residue-gathering
    leaves 1.3e-7 J after moving 1.6e-15 m^3 of metal at 2500 K (1.8e4 J
    per kg moved), reported by the energyBalance function object. Solid
    metal, also an unmelted particle smaller than half a cell, is never
    moved.

    Selected in fvSolution's alpha dictionary:
        gatherResidue   yes;    // default no
        residueReach    10;     // [face steps], default 10
    The volume moved so far is the registered uniform field residueGathered
    [m^3].

\*---------------------------------------------------------------------------*/

#ifndef residueGathering_H
#define residueGathering_H

#include "volFields.H"
#include "surfaceFields.H"
#include "uniformDimensionedFields.H"
#include "meltingModel.H"

namespace Foam
{

class residueGathering
{
    const fvMesh& mesh_;

    const meltingModel& melting_;

    // How far from a metal cell residue is gathered [face steps].
    const label reach_;

    // The metal volume moved since the melt began [m^3], kept with each
    // written time (uniform/residueGathered), so that a restarted run
    // carries on with it; the metalDispersion function object reports it.
    uniformDimensionedScalarField moved_;

public:

    residueGathering(const fvMesh& mesh, const meltingModel& melting, label reach);

    // The gathering's metal volume flux [m^3/s] over a step of deltaT,
    // given the metal fraction after the alpha equation and the
    // temperature (molten: the equilibrium liquid fraction above one half;
    // a cell's liquid-fraction field lags a step behind metal that has
    // just flowed into it); zero where nothing moves.
    tmp<surfaceScalarField> flux
    (
        const volScalarField& alpha,
        const volScalarField& T,
        const dimensionedScalar& deltaT
    );

    scalar moved() const { return moved_.value(); }
};

}

#endif
