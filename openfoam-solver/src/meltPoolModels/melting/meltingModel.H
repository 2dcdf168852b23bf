/*---------------------------------------------------------------------------*\
    meltPoolModels: physics models of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Class
    Foam::meltingModel

Description
    Melting and solidification of the metal: the liquid fraction f(T) of
    the metal rises linearly from 0 at the solidus to 1 at the liquidus
    (lever rule), the latent heat of fusion is released or taken up with
    it, and solid metal is held still by a Carman-Kozeny (Darcy) drag
        S = -C (1 - f)^2 / (f^3 + b) U
    (Voller and Prakash, Int. J. Heat Mass Transfer 30 (1987) 1709).

    The temperature equation is closed by the iterative source
    linearisation of Voller and Swaminathan (Numer. Heat Transfer B 19
    (1991) 175): each iteration solves for T with the latent term
    linearised about the current liquid fraction, then updates it; the
    iterations stop when no cell's liquid fraction changes by more than
    the tolerance.

    From the metal's sub-dictionary of constant/transportProperties:

        solidus         1900;       // [K]
        liquidus        1950;       // [K]
        latentHeat      2.9e5;      // of fusion [J/kg]
        darcyConstant   1e10;       // C [kg/(m^3 s)]
        darcyEpsilon    1e-3;       // b, avoids division by zero

    and from system/fvSolution, solvers/T (or the PIMPLE dictionary):

        liquidFractionTolerance     1e-6;
        maxLiquidFractionIterations 50;

\*---------------------------------------------------------------------------*/

#ifndef meltingModel_H
#define meltingModel_H

#include "volFields.H"

namespace Foam
{

class meltingModel
{
    scalar solidus_;
    scalar liquidus_;
    scalar latentHeat_;
    scalar darcyConstant_;
    scalar darcyEpsilon_;

public:

    explicit meltingModel(const dictionary& metalDict);

    scalar solidus() const { return solidus_; }
    scalar liquidus() const { return liquidus_; }
    scalar latentHeat() const { return latentHeat_; }

    // Equilibrium liquid fraction at temperature T.
    scalar liquidFraction(const scalar T) const;
    tmp<volScalarField> liquidFraction(const volScalarField& T) const;

    // Temperature of the liquid fraction f on the mushy line.
    scalar temperature(const scalar f) const;

    // Slope df/dT of the linearisation: 1/(liquidus - solidus) where a
    // cell is melting or solidifying (its temperature and liquid fraction
    // disagree, or it is mushy), 0 elsewhere; of one cell and per cell.
    scalar slope(const scalar T, const scalar f) const;
    tmp<volScalarField::Internal> slope
    (
        const volScalarField& T,
        const volScalarField& f
    ) const;

    // Darcy coefficient C (1 - f)^2/(f^3 + b) [kg/(m^3 s)].
    tmp<volScalarField> darcyCoefficient(const volScalarField& f) const;
};

} // End namespace Foam

#endif
