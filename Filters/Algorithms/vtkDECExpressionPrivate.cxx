// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDECExpressionPrivate.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkFunctionParser.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"

#include <cctype>
#include <cmath>
#include <sstream>

namespace
{
/// vtkFunctionParser with its Parse() reachable, to tell syntax errors from evaluation errors.
class ExpressionParser : public vtkFunctionParser
{
public:
  static ExpressionParser* New();
  vtkTypeMacro(ExpressionParser, vtkFunctionParser);
  int ParseFunction() { return this->Parse(); }
  /// True when the parsed function divides a vector by a scalar somewhere.
  bool DividesVectors() const
  {
    for (int i = 0; i < this->ByteCodeSize; ++i)
    {
      if (this->ByteCode[i] == VTK_PARSER_VECTOR_OVER_SCALAR)
      {
        return true;
      }
    }
    return false;
  }

protected:
  ExpressionParser() = default;
  ~ExpressionParser() override = default;

private:
  ExpressionParser(const ExpressionParser&) = delete;
  void operator=(const ExpressionParser&) = delete;
};
vtkStandardNewMacro(ExpressionParser);

/// The text of a VTK error message without its "ERROR: In file, line / class (ptr): " prefix.
std::string StripVTKPrefix(const char* text)
{
  std::string message = text ? text : "";
  const std::string::size_type colon = message.rfind("): ");
  if (colon != std::string::npos)
  {
    message = message.substr(colon + 3);
  }
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
  {
    message.pop_back();
  }
  return message;
}

/// End of the operand of a '/' that starts at `i`: an optional sign, then a
/// number, a name (with its call's parentheses) or a parenthesized group, then
/// any '^' power (which binds tighter than '/').
std::size_t OperandEnd(const std::string& text, std::size_t i)
{
  auto skipSpaces = [&]() {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])))
    {
      ++i;
    }
  };
  auto skipGroup = [&]() { // text[i] == '('
    int depth = 0;
    for (; i < text.size(); ++i)
    {
      depth += text[i] == '(' ? 1 : (text[i] == ')' ? -1 : 0);
      if (depth == 0)
      {
        ++i;
        return;
      }
    }
  };
  skipSpaces();
  if (i < text.size() && (text[i] == '-' || text[i] == '+'))
  {
    ++i;
    skipSpaces();
  }
  if (i < text.size() && text[i] == '(')
  {
    skipGroup();
  }
  else if (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.'))
  {
    while (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.'))
    {
      ++i;
    }
    if (i < text.size() && (text[i] == 'e' || text[i] == 'E'))
    {
      ++i;
      if (i < text.size() && (text[i] == '-' || text[i] == '+'))
      {
        ++i;
      }
      while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])))
      {
        ++i;
      }
    }
  }
  else
  {
    while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_'))
    {
      ++i;
    }
    skipSpaces();
    if (i < text.size() && text[i] == '(')
    {
      skipGroup();
    }
  }
  skipSpaces();
  if (i < text.size() && text[i] == '^')
  {
    return OperandEnd(text, i + 1);
  }
  return i;
}

/**
 * The expression with every division a / b written a * (1 / (b)). VTK 9.2's
 * parser divides a vector by a zero scalar without a word (x*iHat/0 gives
 * x*iHat), but checks a scalar division; the rewritten expression divides only
 * scalars, so evaluating it tells whether any divisor is 0.
 */
std::string ScalarDivisions(const std::string& text)
{
  std::string result;
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    if (text[i] != '/')
    {
      result += text[i];
      continue;
    }
    const std::size_t end = OperandEnd(text, i + 1);
    result += "*(1/(" + ScalarDivisions(text.substr(i + 1, end - i - 1)) + "))";
    i = end - 1;
  }
  return result;
}
}

struct vtkDECExpressionEvaluator::Internals
{
  void SetPoint(const double p[3])
  {
    for (int i = 0; i < 6; ++i)
    {
      if (this->Scalar[i] >= 0)
      {
        this->Parser->SetScalarVariableValue(this->Scalar[i], p[i % 3]);
      }
    }
    if (this->Coords >= 0)
    {
      this->Parser->SetVectorVariableValue(this->Coords, p[0], p[1], p[2]);
    }
    this->Message.clear();
  }

  vtkNew<ExpressionParser> Parser;
  vtkSmartPointer<ExpressionParser> Divisors; // set when the expression divides a vector
  vtkNew<vtkCallbackCommand> Observer;
  std::string Message; // the first error or warning of the parsers since the last point
  int Scalar[6] = { -1, -1, -1, -1, -1, -1 };
  int Coords = -1;
};

vtkDECExpressionEvaluator::vtkDECExpressionEvaluator()
  : Internal(new Internals)
{
}

vtkDECExpressionEvaluator::~vtkDECExpressionEvaluator() = default;

bool vtkDECExpressionEvaluator::Initialize(const std::string& expression, std::string& error)
{
  Internals& self = *this->Internal;
  self.Observer->SetClientData(&self.Message);
  self.Observer->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
    auto* message = static_cast<std::string*>(clientData);
    if (message->empty())
    {
      *message = StripVTKPrefix(static_cast<const char*>(callData));
    }
  });
  self.Parser->AddObserver(vtkCommand::ErrorEvent, self.Observer);
  self.Parser->AddObserver(vtkCommand::WarningEvent, self.Observer);
  self.Parser->SetReplaceInvalidValues(false);
  const char* scalars[6] = { "x", "y", "z", "coordsX", "coordsY", "coordsZ" };
  for (int i = 0; i < 6; ++i)
  {
    self.Parser->SetScalarVariableValue(scalars[i], 0.0);
    self.Scalar[i] = self.Parser->GetScalarVariableIndex(scalars[i]);
  }
  self.Parser->SetVectorVariableValue("coords", 0.0, 0.0, 0.0);
  self.Coords = self.Parser->GetVectorVariableIndex("coords");
  self.Parser->SetFunction(expression.c_str());
  self.Message.clear();
  if (expression.empty() || !self.Parser->ParseFunction())
  {
    error = self.Message.empty() ? std::string("empty expression") : self.Message;
    return false;
  }
  // Only the variables the expression uses are set at every point.
  for (int i = 0; i < 6; ++i)
  {
    if (!self.Parser->GetScalarVariableNeeded(self.Scalar[i]))
    {
      self.Scalar[i] = -1;
    }
  }
  if (!self.Parser->GetVectorVariableNeeded(self.Coords))
  {
    self.Coords = -1;
  }
  if (self.Parser->DividesVectors())
  {
    self.Divisors = vtkSmartPointer<ExpressionParser>::New();
    self.Divisors->AddObserver(vtkCommand::ErrorEvent, self.Observer);
    self.Divisors->AddObserver(vtkCommand::WarningEvent, self.Observer);
    self.Divisors->SetReplaceInvalidValues(false);
    for (int i = 0; i < 6; ++i)
    {
      self.Divisors->SetScalarVariableValue(scalars[i], 0.0);
    }
    self.Divisors->SetVectorVariableValue("coords", 0.0, 0.0, 0.0);
    self.Divisors->SetFunction(ScalarDivisions(expression).c_str());
    if (!self.Divisors->ParseFunction())
    {
      self.Divisors = nullptr; // cannot check (should not happen): evaluate as VTK does
      self.Message.clear();
    }
  }
  return true;
}

bool vtkDECExpressionEvaluator::Evaluate(const double p[3], bool vector, double out[3])
{
  Internals& self = *this->Internal;
  self.SetPoint(p);
  if (self.Divisors)
  {
    // Only to see that no divisor is 0; the values come from the expression as written.
    for (int i = 0; i < 6; ++i)
    {
      self.Divisors->SetScalarVariableValue(i, p[i % 3]);
    }
    self.Divisors->SetVectorVariableValue(0, p[0], p[1], p[2]);
    if (self.Divisors->IsVectorResult())
    {
      self.Divisors->GetVectorResult();
    }
    else
    {
      self.Divisors->GetScalarResult();
    }
    if (!self.Message.empty())
    {
      out[0] = out[1] = out[2] = 0.0;
      return false;
    }
  }
  // One evaluation per point: Get*Result() evaluates (Is*Result() would do it again).
  if (vector)
  {
    const double* r = self.Parser->GetVectorResult();
    out[0] = r[0];
    out[1] = r[1];
    out[2] = r[2];
    return self.Message.empty() && std::isfinite(out[0]) && std::isfinite(out[1]) &&
      std::isfinite(out[2]);
  }
  out[0] = self.Parser->GetScalarResult();
  return self.Message.empty() && std::isfinite(out[0]);
}

int vtkDECExpressionEvaluator::ResultType(const double p[3])
{
  Internals& self = *this->Internal;
  self.SetPoint(p);
  if (self.Parser->IsScalarResult())
  {
    return 1;
  }
  return self.Message.empty() && self.Parser->IsVectorResult() ? 3 : 0;
}

std::string vtkDECExpressionEvaluator::Reason(bool vector, const double out[3]) const
{
  if (!this->Internal->Message.empty())
  {
    return this->Internal->Message;
  }
  std::ostringstream msg;
  msg.precision(17);
  msg << "non-finite value (" << out[0];
  if (vector)
  {
    msg << ", " << out[1] << ", " << out[2];
  }
  msg << ")";
  return msg.str();
}
