#include "constantAbsorption.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace absorptionModels
{
    defineTypeNameAndDebug(constant, 0);
    addToRunTimeSelectionTable(absorptionModel, constant, dictionary);
}
}


Foam::absorptionModels::constant::constant(const dictionary& dict)
:
    absorptivity_(dict.get<scalar>("absorptivity"))
{
    if (absorptivity_ < 0 || absorptivity_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "absorptivity " << absorptivity_ << " is not between 0 and 1"
            << exit(FatalIOError);
    }
}
