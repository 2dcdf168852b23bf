// Temperature with the latent heat of fusion of the metal,
//     rhoCp DT/Dt - div(kappa grad T)
//       = Q_laser - Q_losses - rho_m L [d(alpha f)/dt + div(alphaPhi f)],
// Q_losses the surface heat losses (evaporation, radiation, convection),
// linearised about the T of each liquid-fraction iteration.
// The time derivative uses the chord heat capacity (h(T) - h(T_old))/
// (T - T_old) of each phase, weighted by the old metal fraction, so that a
// step changes the enthalpy by exactly what flows in, also where Cp
// depends on T; the advection is div(rhoCpPhi T) - T div(rhoCpPhi), with
// rhoCpPhi consistent with the MULES metal flux, which with the alpha
// equation makes constant heat capacities conserve energy to round-off.
// The latent term is closed by the liquid-fraction iteration of Voller and
// Swaminathan (1991): alpha f is linearised about the current f as
// alpha (f + s (T - T_f(f))), with s = df/dT where the cell changes phase
// (meltingModel::slope). The iteration stops when no cell's metal liquid
// fraction (alpha f) changes by more than the tolerance, and no cell the
// last solve took across the solidus or the liquidus is left unlinearised.
{
    const dictionary& TControls = mesh.solverDict(T.name());
    const scalar liquidFractionTolerance =
        TControls.lookupOrDefault<scalar>("liquidFractionTolerance", 1e-6);
    const label maxLiquidFractionIterations =
        TControls.lookupOrDefault<label>("maxLiquidFractionIterations", 50);

    if (laser.valid())
    {
        laserPowerDensity.ref() = laser->powerDensity
        (
            metalSurface,
            runTime.value() - runTime.deltaTValue(),
            runTime.value()
        );
        laserAbsorbedPower.value() = laser->absorbedPower();
    }

    surfaceLoss.correct();

    // The metal fraction bounded to [0, 1] wherever it weights a cell's
    // heat capacity, conductivity or latent heat, as interFoam's mixture
    // bounds it for the viscosity (incompressibleTwoPhaseMixture): MULES
    // leaves undershoots in the gas beside a fast melt (to -6.7e-4 in the
    // default layer's first 10 us), and with the metal's rho Cp 3800 times
    // the argon's one below -2.6e-4 made the cell's heat capacity negative
    // (seen: its temperature ran away and the evaporation flux overflowed
    // at 7.3 us of that layer's track 1). The advection keeps the MULES
    // flux, so energy is conserved but for what the bound takes away.
    const auto bounded = [](const volScalarField& a)
    {
        return min(max(a, dimensionedScalar(dimless, Zero)), dimensionedScalar("one", dimless, 1.0));
    };
    const volScalarField metal(bounded(alpha1));
    const volScalarField metalOld(bounded(alpha1.oldTime()));

    const volScalarField CpMetal(metalThermo.Cp(T));
    const volScalarField CpGas(gasThermo.Cp(T));
    rhoCp = metal*rho1*CpMetal + (1 - metal)*rho2*CpGas;
    kappa = metal*metalThermo.kappa(T) + (1 - metal)*gasThermo.kappa(T);

    // Consistent with the MULES metal flux alphaPhi10 (interFoam's name:
    // the metal volume flux of the alpha equation, from interFoam's
    // alphaEqn.H, which alphaEqnSubCycle.H includes from OpenFOAM's source
    // tree), so that constant properties conserve energy exactly.
    const surfaceScalarField rhoCpPhi
    (
        "rhoCpPhi",
        alphaPhi10*rho1*fvc::interpolate(CpMetal)
      + (phi - alphaPhi10)*rho2*fvc::interpolate(CpGas)
    );

    const volScalarField capacityFlux(fvc::div(rhoCpPhi));

    const dimensionedScalar L("latentHeat", dimEnergy/dimMass, melting.latentHeat());
    const dimensionedScalar rDeltaT(1/runTime.deltaT());
    const volScalarField::Internal latentOld
    (
        rho1*L*metalOld()*liquidFraction.oldTime()()
    );

    // Conduction and convection: kappa and the fluxes are those of the
    // step, so with fvSolution's T entry `lagTransport yes` (default no)
    // their matrix is assembled once, before the liquid-fraction iteration,
    // and the convection scheme's limiter (limitedLinear) is that of the
    // temperature the step starts from instead of each iterate's; without
    // it every iteration assembles them again (a gradient of T for the
    // limiter each time).
    const bool lagTransport = TControls.lookupOrDefault<Switch>("lagTransport", false);
    const auto transportOfT = [&]()
    {
        return fvm::div(rhoCpPhi, T) - fvm::Sp(capacityFlux, T) - fvm::laplacian(kappa, T);
    };
    // The latent heat the metal flux carries, rho_m L div(alphaPhi f_face),
    // likewise: with lagTransport that of the liquid fraction the step
    // starts from, so that an iterate's f does not change the explicit
    // source the next iterate is solved with.
    const auto latentTransport = [&]()
    {
        return fvc::div(alphaPhi10*rho1*L*fvc::interpolate(liquidFraction));
    };
    tmp<fvScalarMatrix> lagged;
    tmp<volScalarField> laggedLatent;
    if (lagTransport)
    {
        lagged = transportOfT();
        laggedLatent = latentTransport();
    }

    scalar change = GREAT;
    label iteration = 0;
    while (change > liquidFractionTolerance && iteration < maxLiquidFractionIterations)
    {
        ++iteration;
        const volScalarField::Internal slope(melting.slope(T, liquidFraction));
        volScalarField::Internal meltingTemperature
        (
            IOobject("meltingTemperature", runTime.timeName(), mesh),
            mesh,
            dimensionedScalar(dimTemperature, Zero)
        );
        forAll(meltingTemperature, celli)
        {
            meltingTemperature[celli] = melting.temperature(liquidFraction[celli]);
        }

        volScalarField::Internal rhoCpChord
        (
            IOobject("rhoCpChord", runTime.timeName(), mesh),
            mesh,
            dimensionedScalar(rhoCp.dimensions(), Zero)
        );
        rhoCpChord.field() =
            metalOld.primitiveField()*rho1.value()*metalThermo.chordCp(T, T.oldTime())
          + (1 - metalOld.primitiveField())*rho2.value()*gasThermo.chordCp(T, T.oldTime());

        fvScalarMatrix TEqn
        (
            fvm::Sp(rDeltaT*rhoCpChord, T) - rDeltaT*rhoCpChord*T.oldTime()()
          + (lagTransport ? tmp<fvScalarMatrix>(lagged()) : transportOfT())
         ==
            laserPowerDensity()
          - surfaceLoss.sink(T)
          - rDeltaT*(rho1*L*metal()*(liquidFraction() - slope*meltingTemperature) - latentOld)
          - fvm::Sp(rDeltaT*rho1*L*metal()*slope, T)
          - (lagTransport ? tmp<volScalarField>(laggedLatent()) : latentTransport())
          + fvOptions(rhoCp, T)
        );

        TEqn.relax();
        fvOptions.constrain(TEqn);
        TEqn.solve();
        fvOptions.correct(T);
        #include "checkTemperature.H"

        change = 0;
        forAll(liquidFraction, celli)
        {
            const scalar updated = min
            (
                max
                (
                    liquidFraction[celli]
                  + slope[celli]*(T[celli] - meltingTemperature[celli]),
                    scalar(0)
                ),
                scalar(1)
            );
            // Weighted by the metal fraction: the liquid fraction of gas
            // carries no latent heat and must not hold up convergence.
            change = max(change, metal[celli]*mag(updated - liquidFraction[celli]));
            // A cell that the solve took across the solidus (or the
            // liquidus) had no slope in the linearisation, so its update
            // is none: it is not converged until another iteration has
            // linearised it about the solved temperature (without this
            // the iteration ended there, the cell's latent heat left to
            // the next step).
            if (slope[celli] == 0 && melting.slope(T[celli], liquidFraction[celli]) > 0)
            {
                change = max
                (
                    change,
                    metal[celli]*mag(melting.liquidFraction(T[celli]) - liquidFraction[celli])
                );
            }
            liquidFraction[celli] = updated;
        }
        reduce(change, maxOp<scalar>());
        liquidFraction.correctBoundaryConditions();
    }

    surfaceLoss.correctPowers(T);

    rhoBuoyancy = metal*rho1*metalThermo.buoyancyFactor(T) + (1 - metal)*rho2*gasThermo.buoyancyFactor(T);

    Info<< "Liquid fraction: " << iteration << " iteration(s), max change "
        << change << " (tolerance " << liquidFractionTolerance << ")" << endl;
    if (change > liquidFractionTolerance)
    {
        WarningInFunction
            << "liquid fraction not converged within "
            << maxLiquidFractionIterations << " iterations at time "
            << runTime.timeName() << " (max change " << change << ")" << endl;
    }
    Info<< "Absorbed laser power " << laserAbsorbedPower.value() << " W, T min/max "
        << gMin(T.primitiveField()) << " / " << gMax(T.primitiveField()) << endl;
}
