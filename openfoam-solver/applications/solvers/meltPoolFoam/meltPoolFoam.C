/*---------------------------------------------------------------------------*\
    meltPoolFoam: part of the PBF process-simulation workflow.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Application
    meltPoolFoam

Description
    Melt-pool solver for laser powder bed fusion: two incompressible,
    immiscible phases (metal and gas) with VoF interface capturing, as
    OpenFOAM v1912's interFoam, whose VoF include files (alpha equation,
    MULES, Courant numbers) it uses from the source tree at build time; plus
    a temperature equation with the latent heat of fusion (iterative
    liquid-fraction update), Carman-Kozeny damping of solid metal, a
    moving laser heat source selected at run time (constant/
    heatSourceProperties), and the forces (surface tension sigma(T) with
    Marangoni stress, recoil pressure) and heat losses (evaporation,
    radiation, convection) of the metal surface, selected at run time
    (constant/surfaceProperties). Static mesh; Euler time stepping.

    One file per equation: createFields.H, alphaEqnSubCycle.H (VoF),
    UEqn.H, pEqn.H, TEqn.H; setDeltaT.H adds the laser-travel and capillary
    limits to interFoam's Courant limits and says which one set each step;
    selectStep.H skips the flow while no metal is liquid (thermal-only
    steps); stopWhenSolid.H ends the cooling once the metal is solid.
    With fvSolution's PIMPLE flowRegion, alphaEqnOnRegion.H and
    flowOnRegion.H solve the flow on the cells that can move (flowRegion.H).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "CMULES.H"
#include "EulerDdtScheme.H"
#include "localEulerDdtScheme.H"
#include "CrankNicolsonDdtScheme.H"
#include "subCycle.H"
#include "immiscibleIncompressibleTwoPhaseMixture.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "fvcSmooth.H"
#include "uniformDimensionedFields.H"
#include "localMax.H"
#include "profiling.H"

#include "faceReconstruction.H"
#include "heatSourceModel.H"
#include "phaseThermo.H"
#include "meltingModel.H"
#include "surfaceForces.H"
#include "surfaceHeatLosses.H"
#include "residueGathering.H"
#include "flowRegion.H"
#include "fixedFluxPressureFvPatchScalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Laser melting of a metal powder bed: two incompressible phases"
        " (metal, gas) by VoF, laser heat source, melting and solidification"
        " with latent heat, surface tension, Marangoni stress, recoil pressure"
        " and surface heat losses."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "initContinuityErrs.H"
    #include "createControl.H"
    #include "createTimeControls.H"
    #include "createFields.H"
    #include "createPeakTemperature.H"
    // interFoam's VoF files, from OpenFOAM's source tree (Make/options):
    // createAlphaFluxes.H (alphaPhi10, the metal flux), alphaControls.H,
    // alphaEqnSubCycle.H (MULES), CourantNo.H, alphaCourantNo.H.
    #include "createAlphaFluxes.H"

    turbulence->validate();

    if (!LTS)
    {
        #include "CourantNo.H"
        #include "setInitialDeltaT.H"
    }

    // The largest metal liquid fraction (alpha times liquid fraction) of
    // any cell: with none, selectStep.H skips the flow.
    const auto liquidMetal = [&]()
    {
        return gMax(scalarField(alpha1.primitiveField()*liquidFraction.primitiveField()));
    };
    scalar maxLiquidMetal = liquidMetal();
    bool flowStep = true;
    bool beamOn = false;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "CourantNo.H"
        #include "alphaCourantNo.H"
        #include "selectStep.H"
        #include "metalCourantNo.H"
        #include "setDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        if (!flowStep)
        {
            addProfiling(thermalOnly, "meltPoolFoam::TEqn");
            #include "TEqn.H"
        }

        while (flowStep && pimple.loop())
        {
            addProfiling(alpha, "meltPoolFoam::alphaEqn");
            #include "alphaControls.H"
            if (flowCells.valid())
            {
                flowCells->update(alpha1, liquidFraction);
                #include "alphaEqnOnRegion.H"
            }
            else
            {
                #include "alphaEqnSubCycle.H"
            }
            #include "gatherResidue.H"

            mixture.correct();
            endProfiling(alpha);

            addProfiling(temperature, "meltPoolFoam::TEqn");
            #include "TEqn.H"
            endProfiling(temperature);

            if (pimple.frozenFlow())
            {
                continue;
            }

            {
                addProfiling(surfaceForces, "meltPoolFoam::surfaceForces");
                metalSurfaceForces.correct();
            }

            if (flowCells.valid())
            {
                #include "flowOnRegion.H"
            }
            else
            {
                const volVectorField& tangentialForce = metalSurfaceForces.tangentialForce();
                const surfaceScalarField& normalFaceForce = metalSurfaceForces.faceForce();
                const auto viscousStress = [&](const volScalarField& rho, volVectorField& U)
                {
                    return turbulence->divDevRhoReff(rho, U);
                };
                const labelList pressureReferences(pRefCell >= 0 ? labelList(1, pRefCell) : labelList());

                addProfiling(momentum, "meltPoolFoam::UEqn");
                #include "UEqn.H"
                endProfiling(momentum);

                while (pimple.correct())
                {
                    addProfiling(pressure, "meltPoolFoam::pEqn");
                    #include "pEqn.H"
                }
            }

            if (pimple.turbCorr())
            {
                turbulence->correct();
            }
        }

        maxLiquidMetal = liquidMetal();
        Info<< "Largest metal liquid fraction " << maxLiquidMetal << endl;

        #include "peakTemperature.H"
        #include "stopWhenSolid.H"

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}
