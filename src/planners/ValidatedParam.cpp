#include "ompl_mcoa/planners/ValidatedParam.h"

#include <stdexcept>

#include <ompl/util/Console.h>

namespace ompl_mcoa
{
    ValidatedParam::ValidatedParam(optim::Param param) : GenericParam(param.name), param_(std::move(param))
    {
        setRangeSuggestion(param_.range);
    }

    bool ValidatedParam::setValue(const std::string &value)
    {
        try
        {
            param_.set(value);
            lastError_.clear();
            return true;
        }
        catch (const std::invalid_argument &e)
        {
            lastError_ = e.what();
        }
        catch (const std::out_of_range &e)
        {
            lastError_ = "parameter '" + name_ + "': " + e.what();
        }
        // The optimizer's messages name the parameter by its own name; under the planner it may
        // carry a prefix (optimizer_...), so say which planner parameter was refused too.
        if (param_.name != name_)
            lastError_ = "parameter '" + name_ + "': " + lastError_;
        // A setter's own refusal may not state what it accepts; the suggestion does.
        if (!param_.range.empty() && lastError_.find("accepted") == std::string::npos &&
            lastError_.find("not one of") == std::string::npos && lastError_.find(param_.range) == std::string::npos)
            lastError_ += " (accepted: " + param_.range + ")";
        OMPL_ERROR("%s", lastError_.c_str());
        return false;
    }

    std::string ValidatedParam::getValue() const
    {
        return param_.get ? param_.get() : "";
    }
}  // namespace ompl_mcoa
