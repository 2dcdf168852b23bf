/*---------------------------------------------------------------------------*\
    meltPoolFunctionObjects: measurements of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Class
    Foam::functionObjects::energyBalance

Description
    Energy and metal-mass balance of a meltPoolFoam run, integrated over
    every time step and written as CSV (postProcessing/<name>/<startTime>/
    energyBalance.csv) at the function object's write interval:

        change of enthalpy = absorbed laser energy + heat in through the
                             boundaries - surface heat losses

    with the enthalpy H = sum over cells of V [alpha rho_m (h_m(T) + L f)
    + (1 - alpha) rho_g h_g(T)], h(T) the integral of Cp from 298 K, so that
    temperature-dependent heat capacities are counted as they are. The
    boundary heat flow is kappa snGrad(T) over the non-coupled patches, as
    the temperature equation discretises it; heldCellMaxT_K is the hottest
    temperature so far of a cell beside a patch that holds T fixed (the
    plate's bottom: it must stay cold for that boundary to stay out of the
    melt). The surface heat losses
    (evaporation, radiation, convection) are those the solver applied, as it
    publishes them (surfaceHeatLosses), one column pair per loss: its power
    <name>Loss_W and the energy <name>LossEnergy_J lost so far. The relative
    imbalance is the
    imbalance over the absorbed energy (or over the enthalpy change when no
    laser shines). Metal mass: rho_m times the integral of alpha. The
    initial enthalpy and mass and the energies so far are kept with each
    written time (uniform/functionObjects), so that a run restarted from
    it balances from the start of the first run.

        energyBalance
        {
            type    energyBalance;
            libs    ("libmeltPoolFunctionObjects.so");
        }

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_energyBalance_H
#define functionObjects_energyBalance_H

#include "fvMeshFunctionObject.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "OFstream.H"
#include "phaseThermo.H"
#include "meltingModel.H"

namespace Foam
{
namespace functionObjects
{

class energyBalance
:
    public fvMeshFunctionObject
{
    word metalName_;
    word gasName_;
    scalar metalDensity_;
    scalar gasDensity_;
    autoPtr<phaseThermo> metal_;
    autoPtr<phaseThermo> gas_;
    autoPtr<meltingModel> melting_;
    autoPtr<OFstream> csv_;

    bool started_;
    scalar initialEnthalpy_;
    scalar initialMetalMass_;
    scalar absorbedEnergy_;
    scalar boundaryEnergy_;
    scalar heldCellMaxT_;

    // The solver's surface heat losses: names, last powers, energies.
    wordList lossNames_;
    scalarField lossPowers_;
    scalarField lossEnergies_;

    // Last step's figures, for write().
    scalar laserPower_;
    scalar boundaryHeatFlow_;
    scalar enthalpy_;
    scalar metalMass_;

    void readMaterial();

    scalar enthalpy
    (
        const volScalarField& alpha,
        const volScalarField& T,
        const volScalarField& liquidFraction
    ) const;

    scalar metalMass(const volScalarField& alpha) const;

public:

    TypeName("energyBalance");

    energyBalance(const word& name, const Time& runTime, const dictionary& dict);

    bool read(const dictionary& dict) override;
    bool execute() override;
    bool write() override;
};

} // End namespace functionObjects
} // End namespace Foam

#endif
