"""Does learning lower the entropy of behaviour on FrozenLake (4x4, slippery)? Run:
python examples/protocol_frozenlake.py --seeds 10"""

from protocol_tabular import main

if __name__ == "__main__":
    main("FrozenLake-v1", episodes=3000, every=2000, alpha=0.1, gamma=0.99, eps=0.1)
