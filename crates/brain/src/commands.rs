//! `Commands`: replays a given sequence of motor commands.

use crate::brain::{Brain, BrainError};
use crate::senses::{Motor, Needs, Senses};

/// Plays `commands` in order, one per step, then stands still (or starts over if `repeat`).
#[derive(Clone, Debug, PartialEq)]
pub struct Commands {
    commands: Vec<Motor>,
    repeat: bool,
    next: usize,
}

impl Commands {
    /// A player for `commands`.
    pub fn new(commands: Vec<Motor>, repeat: bool) -> Self {
        Self {
            commands,
            repeat,
            next: 0,
        }
    }

    /// Commands still to play (`None` when repeating).
    pub fn remaining(&self) -> Option<usize> {
        (!self.repeat).then(|| self.commands.len().saturating_sub(self.next))
    }
}

impl Brain for Commands {
    fn name(&self) -> &str {
        "commands"
    }

    fn needs(&self) -> Needs {
        Needs::default()
    }

    fn step(&mut self, _senses: &Senses) -> Result<Motor, BrainError> {
        if self.commands.is_empty() {
            return Ok(Motor::default());
        }
        if self.next >= self.commands.len() {
            if !self.repeat {
                return Ok(Motor::default());
            }
            self.next = 0;
        }
        let m = self.commands[self.next];
        self.next += 1;
        Ok(m)
    }

    fn reset(&mut self) {
        self.next = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plays_then_stops_or_repeats() {
        let seq = vec![
            Motor {
                forward: 1.0,
                turn: 0.0,
            },
            Motor {
                forward: 0.0,
                turn: 2.0,
            },
        ];
        let s = Senses::default();
        let mut once = Commands::new(seq.clone(), false);
        let got: Vec<Motor> = (0..3).map(|_| once.step(&s).unwrap()).collect();
        assert_eq!(got, vec![seq[0], seq[1], Motor::default()]);
        let mut rep = Commands::new(seq.clone(), true);
        let got: Vec<Motor> = (0..3).map(|_| rep.step(&s).unwrap()).collect();
        assert_eq!(got, vec![seq[0], seq[1], seq[0]]);
    }
}
