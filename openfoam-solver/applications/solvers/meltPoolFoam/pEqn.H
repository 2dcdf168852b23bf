// Pressure as in interFoam on a static mesh, with the normal surface forces
// where interFoam has its surface tension, but with the face mobility of
// the momentum equation's own diagonal:
//     rAUf = 1/interpolate(A),
// the face's resistance the mean of its cells' (the Carman-Kozeny drag of
// solid metal and the inertia rho/dt). interFoam's interpolate(1/A) gives a
// face between solid metal and gas half the gas's mobility: the pressure
// then drove gas through the boundary cells of solid particles, and MULES
// carried their metal out with it into the gas as a fog (issue 12). With
// 1/interpolate(A) such a face is as stiff as the solid, and a face on the
// metal surface as heavy as the mean density of its cells (the face density
// of Basilisk's VoF, the arithmetic mean), so the face forces accelerate the
// mass they act on rather than the gas beside it.
//
// Every face flux is rAUf times a face quantity (H interpolated, the forces,
// the pressure gradient), and the cell velocity is corrected by the
// reconstructed face velocities, not by 1/A of the cell times the
// reconstructed face accelerations: the cell velocities stay consistent
// with the fluxes (issue 12's first try, 1/interpolate(A) with interFoam's
// fluxes of H/A, diverged within 4 steps; interpolate(1/A) with these
// fluxes and this correction, on the quick study's bed, within 1 us). In
// uniform regions this is interFoam's scheme.
{
    volVectorField HbyA(constrainHbyA(UEqn.H()/momentumDiagonal, U, p_rgh));
    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        faceMobility*(fvc::flux(momentumDiagonal*HbyA) + fvc::interpolate(rho)*fvc::ddtCorr(U, phi))
    );
    adjustPhi(phiHbyA, U, p_rgh);

    const surfaceScalarField phig(faceMobility*faceBodyForce*mesh.magSf());

    phiHbyA += phig;

    constrainPressure(p_rgh, U, phiHbyA, faceMobility);

    while (pimple.correctNonOrthogonal())
    {
        const dictionary& controls = mesh.solverDict(p_rgh.select(pimple.finalInnerIter()));
        fvScalarMatrix p_rghEqn
        (
            fvm::laplacian(faceMobility, p_rgh) == fvc::div(phiHbyA)
        );

        // needReference is collective: asked on every rank, not per cell.
        if (p_rgh.needReference())
        {
            for (const label celli : pressureReferences)
            {
                p_rghEqn.setReference(celli, p_rgh[celli], true);
            }
        }

        p_rghEqn.solve(controls);

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - p_rghEqn.flux();

            p_rgh.relax();

            U = HbyA + reconstructFaces(phig - p_rghEqn.flux());
            U.correctBoundaryConditions();
            fvOptions.correct(U);
        }
    }

    #include "continuityErrs.H"

    if (!flowCells.valid())
    {
        #include "pFromPrgh.H"
    }
}
