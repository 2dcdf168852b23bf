// The limits of the time step; the log names the one that set it.
//
// Steps that solve the flow: interFoam's flow and interface Courant limits;
// the laser, which moves at most maxLaserTravel (controlDict, default 0.25)
// of its radius in one step while it heats; and the capillary limit of Brackbill et al.
// (1992), which keeps capillary waves of the shortest resolved wavelength
// stable, times capillaryTimeStepCoeff (controlDict, default 1: the
// criterion as published). With `courantCells metal` (default `all`,
// interFoam's) maxCo holds only in the cells that hold metal
// (metalCourantNo.H) and the whole domain, the gas, is held to maxGasCo
// (default 1): the gas need not be time-accurate, only stable, which the
// implicit (Euler) momentum equation with upwind-based convection and
// PISO's pressure correction are at Courant numbers of order one. Argon
// is 1/2800 as dense as the metal (the material files: 1.623 against 4490
// kg/m^3), so its inertia hardly acts on the melt. Where it meets the
// metal, the interface Courant limit (maxAlphaCo wherever 0.01 < alpha <
// 0.99, over all of those cells' faces) keeps MULES's bound, and MULES's
// implicit predictor (MULESCorr) keeps alpha bounded in the gas.
//
// Thermal-only steps (selectStep.H): the diffusion number of the metal
// cells (alpha > 0.5; sum over a cell's faces of kappa |Sf|/delta, over rhoCp V, times
// the step: AdditiveFOAM's DiNum) at most maxDi (default 10, AdditiveFOAM's;
// the temperature equation is implicit, so this is accuracy, not
// stability), and no step past the time the beam comes on again. While the
// beam heats solid metal they keep the laser-travel and capillary limits
// of the flow steps: the metal melts within one of them, and the flow
// steps that follow start from a temperature field no coarser in time than
// their own.
//
// Either way the step grows by at most 20 % a step (interFoam's), and the
// first step with the beam on after it was off, and the first flow step
// after thermal-only ones with the beam off, start again from
// controlDict's deltaT.
if (adjustTimeStep)
{
    const scalar dt = runTime.deltaTValue();
    const scalar maxGasCo =
        runTime.controlDict().lookupOrDefault<scalar>("maxGasCo", 1);
    const scalar maxDi = runTime.controlDict().lookupOrDefault<scalar>("maxDi", 10);
    const scalar maxLaserTravel =
        runTime.controlDict().lookupOrDefault<scalar>("maxLaserTravel", 0.25);
    const scalar capillaryTimeStepCoeff =
        runTime.controlDict().lookupOrDefault<scalar>("capillaryTimeStepCoeff", 1);

    DynamicList<scalar> limits;
    DynamicList<word> names;
    const auto limit = [&](const word& name, const scalar value)
    {
        limits.append(value);
        names.append(name);
    };

    // The beam's travel matters only while it heats: a move with the
    // beam off (a turn-around) does not limit the step.
    const auto heatingSpeed = [&](const scalar t)
    {
        return laser->path().power(t) > 0 ? laser->path().speed(t) : 0;
    };
    const scalar beamSpeed = !laser.valid() ? 0 : max
    (
        heatingSpeed(runTime.value()),
        heatingSpeed(runTime.value() + dt)
    );
    const auto beamLimits = [&]()
    {
        limit("laser travel", beamSpeed > 0 ? maxLaserTravel*laser->radius()/beamSpeed : GREAT);
        limit("capillary", capillaryTimeStepCoeff*metalSurfaceForces.capillaryTimeStep());
    };

    if (flowStep)
    {
        const bool metalOnly = courantCells == "metal";
        const scalar flowLimit = maxCo/((metalOnly ? metalCoNum : CoNum) + SMALL)*dt;
        const scalar gasLimit = metalOnly ? maxGasCo/(CoNum + SMALL)*dt : GREAT;
        const scalar interfaceLimit = maxAlphaCo/(alphaCoNum + SMALL)*dt;
        const scalar courantLimit = min(min(flowLimit, gasLimit), interfaceLimit);

        limit("flow Courant", flowLimit);
        limit("gas Courant", gasLimit);
        limit("interface Courant", interfaceLimit);
        beamLimits();
        limit
        (
            "growth",
            wasFlowStep || wasBeamOn
          ? min(dt*(1 + 0.1*courantLimit/dt), 1.2*dt)
          : runTime.controlDict().get<scalar>("deltaT")
        );
    }
    else
    {
        // Cells that are mostly metal: an interface cell with a trace of
        // metal has a small part of the metal's heat capacity but the
        // conductance of its metal neighbour's faces, so its diffusion
        // number is many times the metal's (with alpha > 0.01 the default
        // study's bed took steps of 2.8e-6 s).
        const scalarField metal(pos(alpha1.primitiveField() - 0.5));
        const scalarField diffusion
        (
            fvc::surfaceSum(mesh.magSf()*fvc::interpolate(kappa)*mesh.deltaCoeffs())()
           .primitiveField()/(rhoCp.primitiveField()*mesh.V().field())
        );
        const scalar DiNum = gMax(metal*diffusion)*dt;
        const scalar diffusionLimit = maxDi/(DiNum + SMALL)*dt;
        Info<< "Diffusion number of the metal cells: " << DiNum
            << " (maxDi " << maxDi << ": " << diffusionLimit << " s)" << endl;

        limit("diffusion", diffusionLimit);
        if (beamOn)
        {
            beamLimits();
        }
        else
        {
            limit("beam on", beamOnAt - runTime.value());
        }
        limit
        (
            "growth",
            beamOn && !wasBeamOn
          ? runTime.controlDict().get<scalar>("deltaT")
          : min(dt*(1 + 0.1*diffusionLimit/dt), 1.2*dt)
        );
    }
    limit("maxDeltaT", maxDeltaT);

    label which = 0;
    forAll(limits, i)
    {
        if (limits[i] < limits[which]) which = i;
    }
    runTime.setDeltaT(limits[which]);
    if (!flowStep && !beamOn && runTime.value() + runTime.deltaTValue() > beamOnAt)
    {
        // adjustableRunTime rounds the steps to the next write time, which
        // lengthens a step by up to half a step: not into the beam.
        runTime.setDeltaT(beamOnAt - runTime.value(), false);
    }
    // For function objects (metalDispersion): the limit that set this step.
    mesh.data::set("deltaTLimit", string(names[which]));

    Info<< "deltaT = " << runTime.deltaTValue() << " (limited by " << names[which]
        << (flowStep ? "" : ", thermal only") << ")" << endl;
}
