// Momentum as in interFoam, plus the Carman-Kozeny drag that holds solid
// metal still (weighted by the metal fraction: none in the gas), and the
// forces of the metal surface: the normal ones (capillary, recoil) in the
// face-flux form, with gravity and the pressure gradient, so that pEqn.H
// balances them; the tangential (Marangoni) one as a cell force.
// The forces (tangentialForce, normalFaceForce) and the viscous stress
// (viscousStress) are the caller's: the whole mesh's, or the flow region's
// (flowOnRegion.H).

// The metal fraction clipped at 0: MULES leaves round-off undershoots
// (-1e-6) in the gas, where the cold (solid) coefficient is largest, and a
// negative drag there made the momentum matrix's diagonal negative (seen:
// the smoother diverged to 1e297 and stopped on a floating-point trap).
const volScalarField darcy
(
    max(alpha1, dimensionedScalar(dimless, Zero))*melting.darcyCoefficient(liquidFraction)
);

fvVectorMatrix UEqn
(
    fvm::ddt(rho, U) + fvm::div(rhoPhi, U)
  + viscousStress(rho, U)
  + fvm::Sp(darcy, U)
 ==
    fvOptions(rho, U)
  + tangentialForce
);

UEqn.relax();

fvOptions.constrain(UEqn);

// The face mobility and the forces of the faces, shared with pEqn.H (see
// there why the mobility is 1/interpolate(A)).
const volScalarField momentumDiagonal(UEqn.A());
const surfaceScalarField faceMobility("rAUf", 1/fvc::interpolate(momentumDiagonal));
const surfaceScalarField faceBodyForce
(
    "faceBodyForce",
    normalFaceForce - ghf*fvc::snGrad(rhoBuoyancy)
);

if (pimple.momentumPredictor())
{
    // The cell's acceleration reconstructed from its faces' (A times the
    // reconstructed face velocities), as pEqn.H corrects the velocity.
    solve
    (
        UEqn
     ==
        momentumDiagonal*reconstructFaces
        (
            faceMobility*(faceBodyForce - fvc::snGrad(p_rgh))*mesh.magSf()
        )
    );

    fvOptions.correct(U);
}
