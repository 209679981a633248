//! The Co-Simulation states and, per function, the states it may be called in (FMI
//! 2.0.4, section 4.2.4; FMI 3.0's Step Mode is StepComplete, section 4.2.1). A call outside them is an illegal call sequence.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
    Fatal,
}

impl State {
    const fn bit(self) -> u8 {
        1 << self as u8
    }

    /// The worse of the two (Error over every working state, Fatal over Error).
    pub fn max_severity(self, other: State) -> State {
        let rank = |s: State| match s {
            State::Error => 1,
            State::Fatal => 2,
            _ => 0,
        };
        if rank(other) > rank(self) { other } else { self }
    }

    pub fn allows(self, call: Call) -> bool {
        call.allowed_states() & self.bit() != 0
    }
}

const INSTANTIATED: u8 = State::Instantiated.bit();
const INITIALIZATION: u8 = State::InitializationMode.bit();
const STEP_COMPLETE: u8 = State::StepComplete.bit();
const TERMINATED: u8 = State::Terminated.bit();
const ERROR: u8 = State::Error.bit();

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    FmuState,
    DoStep,
    Status,
    InputDerivatives,
    OutputDerivatives,
    DirectionalDerivative,
    /// A function of what the FMU does not offer (FMI 3.0's Event Mode, clocks, Model
    /// Exchange): refused as unsupported in every working state.
    Unsupported,
}

impl Call {
    fn allowed_states(self) -> u8 {
        match self {
            Call::SetDebugLogging | Call::Reset | Call::FmuState => {
                INSTANTIATED | INITIALIZATION | STEP_COMPLETE | TERMINATED | ERROR
            }
            Call::SetupExperiment | Call::EnterInitializationMode => INSTANTIATED,
            Call::ExitInitializationMode => INITIALIZATION,
            Call::Terminate | Call::DoStep => STEP_COMPLETE,
            Call::Get | Call::DirectionalDerivative => INITIALIZATION | STEP_COMPLETE | TERMINATED | ERROR,
            Call::Set | Call::InputDerivatives => INSTANTIATED | INITIALIZATION | STEP_COMPLETE,
            Call::Status => STEP_COMPLETE | TERMINATED,
            Call::OutputDerivatives => STEP_COMPLETE | TERMINATED | ERROR,
            Call::Unsupported => INSTANTIATED | INITIALIZATION | STEP_COMPLETE | TERMINATED,
        }
    }
}
